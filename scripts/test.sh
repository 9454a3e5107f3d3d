# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
## Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
!# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
/# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
/# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
b# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
/# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
v# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
b# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
## Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
Q# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
k# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
2# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
:# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
,# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
b# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
,# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
w# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
g# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
.# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
## Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
W# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
z# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
,# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
b# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
b# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
/# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
w# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
A# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
S# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
z# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
U# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
f# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
B# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
v# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
S# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
z# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
.# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
f# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
$# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
(# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
m# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
$# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
0# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
)# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
/# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
.# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
.# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
/# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
.# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
f# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
[# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
[# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
$# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
{# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
1# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
:# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
}# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
z# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
]# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
]# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
;# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
x# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
B# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
U# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
L# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
R# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
b# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
B# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
U# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
L# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
T# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
Y# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
P# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
E# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
R# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
W# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
b# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
f# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
/# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
b# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
.# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
O# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
C# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
P# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
G# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
R# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
O# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
U# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
P# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
S# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
A# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
N# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
T# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
Z# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
E# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
O# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
N# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
O# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
C# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
P# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
G# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
R# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
O# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
U# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
P# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
B# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
U# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
L# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
B# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
E# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
N# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
C# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
H# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
O# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
F# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
F# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
x# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
A# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
S# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
A# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
N# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
O# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
P# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
T# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
O# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
N# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
S# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
k# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
1# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
:# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
b# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
1# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
U# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
B# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
S# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
A# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
N# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
O# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
P# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
T# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
O# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
N# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
S# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
k# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
1# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
:# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
1# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
x# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
O# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
C# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
P# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
G# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
R# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
O# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
U# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
P# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
S# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
A# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
N# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
T# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
Z# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
E# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
1# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
x# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
B# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
U# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
L# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
R# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
b# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
/# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
b# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
.# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
/# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
y# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
.# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
## Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
R# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
b# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
:# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
y# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
3# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
m# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
g# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
f# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
m# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
y# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
w# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
f# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
$# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
B# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
U# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
L# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
R# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
f# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
j# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
$# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
(# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
)# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
m# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
6# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
0# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
0# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
## Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
w# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
;# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
m# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
,# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
m# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
,# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
## Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
'# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
f# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
v# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
(# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
C# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
2# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
f# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
w# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
g# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
)# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
.# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
## Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
U# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
z# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
w# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
[# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
]# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
(# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
g# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
v# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
)# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
y# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
'# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
## Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
y# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
:# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
f# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
,# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
×# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
1# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
0# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
y# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
f# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
m# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
m# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
## Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
(# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
J# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
2# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
.# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
3# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
8# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
6# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
g# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
2# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
.# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
4# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
8# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
0# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
,# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
y# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
x# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
;# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
g# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
)# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
.# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
f# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
[# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
[# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
$# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
{# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
1# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
:# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
}# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
=# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
z# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
]# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
]# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
;# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
h# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
$# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
B# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
U# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
L# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
R# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
/# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
/# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
g# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
g# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
m# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
~# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
[# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
]# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
l# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
$# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
B# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
U# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
L# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
D# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
I# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
R# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
/# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
/# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
c# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
g# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
u# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
p# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
_# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
"# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
o# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
a# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
r# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
n# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
g# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
-# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
s# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
d# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
 # Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
t# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
m# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
e# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
f# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
i# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.

# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
