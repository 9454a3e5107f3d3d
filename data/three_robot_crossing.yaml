# Three differential-drive robots 120° apart on a circle of radius 5 round (5, 5), each crossing to
# the opposite point: all three straight paths meet in the centre, so they must agree who yields.
# One obstacle sits off the centre. A lower bound on t_f is each robot's free-space minimum time.
robots:
  - name: r1
    model: differential_drive
    initial: [5, 10, 0]
    target: [5, 0, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r2
    model: differential_drive
    initial: [0.669873, 2.5, 0]
    target: [9.33013, 7.5, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r3
    model: differential_drive
    initial: [9.33013, 2.5, 0]
    target: [0.669873, 7.5, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
obstacles:
  - {center: [6.5, 3.5], radius: 1}
min_distance: 1.5
epsilon: 0.01
epsilon0: 0.1
weights: {a: 2, b: 2, c: 1}
objective: time
