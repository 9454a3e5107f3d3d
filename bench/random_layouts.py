#!/usr/bin/env python3
"""Random layouts for the refinement's generality check (bench/run_random_layouts.sh).

random_layouts.py FIRST LAST DIR writes DIR/randNN.yaml for seeds FIRST..LAST-1: 2-4 differential-drive
robots crossing a 10 x 10 field between points near its rim, 1-4 circular obstacles (radius 0.5-1.8),
d in {1, 1.5, 2}, random initial and target headings; the file gives only the problem (defaults for
everything else), as a user would.
"""
import random, math, sys
def gen(seed):
    rnd = random.Random(seed)
    R = rnd.choice([2, 2, 3, 4])
    nobs = rnd.randint(1, 4)
    d = rnd.choice([1.0, 1.5, 2.0])
    obs = []
    while len(obs) < nobs:
        c = (rnd.uniform(2, 8), rnd.uniform(2, 8)); r = rnd.uniform(0.5, 1.8)
        if all(math.hypot(c[0]-o[0][0], c[1]-o[0][1]) > r + o[1] + 0.5 for o in obs): obs.append((c, r))
    def free(p):
        return all(math.hypot(p[0]-o[0][0], p[1]-o[0][1]) > o[1] + 0.6 for o in obs) and 0 <= p[0] <= 10 and 0 <= p[1] <= 10
    robots = []
    pts = []
    while len(robots) < R:
        a = rnd.uniform(0, 2*math.pi)
        p = (5 + 5.5*math.cos(a), 5 + 5.5*math.sin(a)); q = (5 - 5.5*math.cos(a) + rnd.uniform(-1,1), 5 - 5.5*math.sin(a) + rnd.uniform(-1,1))
        if any(math.hypot(p[0]-s[0], p[1]-s[1]) < d + 0.5 or math.hypot(q[0]-s[0], q[1]-s[1]) < d + 0.5 for s in pts): continue
        pts += [p, q]
        th0 = rnd.uniform(-math.pi, math.pi); th1 = rnd.uniform(-math.pi, math.pi)
        robots.append((p, q, th0, th1))
    out = ["robots:"]
    for i, (p, q, a, b) in enumerate(robots):
        out += [f"  - name: r{i+1}", "    model: differential_drive", f"    initial: [{p[0]:.3f}, {p[1]:.3f}, {a:.3f}]",
                f"    target: [{q[0]:.3f}, {q[1]:.3f}, {b:.3f}]", "    control_lower: [-10, -10]", "    control_upper: [10, 10]"]
    out.append("obstacles:")
    for c, r in obs: out.append(f"  - {{center: [{c[0]:.3f}, {c[1]:.3f}], radius: {r:.3f}}}")
    out += [f"min_distance: {d}", "epsilon: 0.01", "epsilon0: 0.1", "weights: {a: 2, b: 2, c: 1}", "objective: time"]
    return "\n".join(out) + "\n"
for s in range(int(sys.argv[1]), int(sys.argv[2])):
    open(f"{sys.argv[3]}/rand{s:02d}.yaml", "w").write(gen(s))
