# Four differential-drive robots at the corners of a square swap diagonally round a central
# obstacle: every straight path runs through the obstacle and through the other robots.
robots:
  - name: r1
    model: differential_drive
    initial: [0, 0, 0]
    target: [10, 10, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r2
    model: differential_drive
    initial: [10, 0, 0]
    target: [0, 10, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r3
    model: differential_drive
    initial: [10, 10, 0]
    target: [0, 0, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r4
    model: differential_drive
    initial: [0, 10, 0]
    target: [10, 0, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
obstacles:
  - {center: [5, 5], radius: 1.5}
min_distance: 2
epsilon: 0.01
epsilon0: 0.1
weights: {a: 2, b: 2, c: 1}
objective: time
