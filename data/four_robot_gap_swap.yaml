# Four differential-drive robots at the corners of a square swap diagonally through the gap between
# two obstacles. The gap is exactly d wide: two robots fit through it side by side only touching,
# and the roundabout the robots would drive in the open (radius d/sqrt(2) round the centre) does
# not fit in it. Best known hard optimum (docs/results.md): t_f = 1.83379 on a uniform grid of
# N = 400 with check points where the replay dips, the four robots through the gap in two head-on
# pairs; two of them round the obstacles' outer sides ends at 1.848 (+0.8 %).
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
  - {center: [2.5, 5], radius: 1.5}
  - {center: [7.5, 5], radius: 1.5}
min_distance: 2
epsilon: 0.01
epsilon0: 0.1
weights: {a: 2, b: 2, c: 1}
objective: time
