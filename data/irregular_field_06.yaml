# An irregular obstacle field: 4 robots crossing a 12 x 12 field past 6 obstacles of radius 0.6-1.5, d = 1
# (bench/irregular_fields.py 6 7, field06). With the defaults (direct, seed 1) the soft optimum cuts an
# obstacle by 0.145 (t_f 1.887); the default run's hard fallback keeps every constraint at t_f 1.90769
# (docs/results.md, "The default run on irregular fields"; tests/test_hard_refinement.cpp, [irregular]).
robots:
  - name: r1
    model: differential_drive
    initial: [11.594, 9.310, 2.821]
    target: [0.893, 2.054, 2.308]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r2
    model: differential_drive
    initial: [4.847, 12.397, 0.149]
    target: [7.712, -1.292, 1.681]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r3
    model: differential_drive
    initial: [-0.350, 4.611, 0.835]
    target: [11.637, 7.806, -1.534]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r4
    model: differential_drive
    initial: [10.072, 11.067, 1.540]
    target: [2.621, -0.007, -1.992]
    control_lower: [-10, -10]
    control_upper: [10, 10]
obstacles:
  - {center: [4.926, 4.100], radius: 0.611}
  - {center: [9.016, 4.758], radius: 0.601}
  - {center: [9.387, 7.670], radius: 1.292}
  - {center: [6.197, 9.463], radius: 0.943}
  - {center: [2.936, 5.882], radius: 1.277}
  - {center: [6.911, 3.411], radius: 0.834}
min_distance: 1.0
epsilon: 0.01
epsilon0: 0.1
weights: {a: 2, b: 2, c: 1}
objective: time
