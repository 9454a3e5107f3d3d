# Eight differential-drive robots evenly spaced on a circle of radius 8 round (5, 5), each going to
# the antipodal point past the paper's two obstacles: a crowded centre, 28 robot pairs.
robots:
  - name: r1
    model: differential_drive
    initial: [13, 5, 0]
    target: [-3, 5, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r2
    model: differential_drive
    initial: [10.6569, 10.6569, 0]
    target: [-0.656854, -0.656854, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r3
    model: differential_drive
    initial: [5, 13, 0]
    target: [5, -3, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r4
    model: differential_drive
    initial: [-0.656854, 10.6569, 0]
    target: [10.6569, -0.656854, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r5
    model: differential_drive
    initial: [-3, 5, 0]
    target: [13, 5, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r6
    model: differential_drive
    initial: [-0.656854, -0.656854, 0]
    target: [10.6569, 10.6569, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r7
    model: differential_drive
    initial: [5, -3, 0]
    target: [5, 13, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r8
    model: differential_drive
    initial: [10.6569, -0.656854, 0]
    target: [-0.656854, 10.6569, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
obstacles:
  - {center: [5, 8], radius: 2}
  - {center: [5, 2], radius: 2}
min_distance: 2
epsilon: 0.01
epsilon0: 0.1
weights: {a: 2, b: 2, c: 1}
objective: time
