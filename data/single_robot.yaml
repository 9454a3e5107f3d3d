# One differential-drive robot in free space, (0, 0, 0) to (6, 3, 0.5). Its minimum time has a
# closed form (docs/results.md): rotate to the line of travel, drive, rotate to the final heading,
# T* = (D + |Δ1| + |Δ2|)/u_max = (6.7082 + 0.4636 + 0.0364)/10 = 0.72082 s.
# Only the problem is given: the search's time scale follows from the layout.
robots:
  - name: r1
    model: differential_drive
    initial: [0, 0, 0]
    target: [6, 3, 0.5]
    control_lower: [-10, -10]
    control_upper: [10, 10]
obstacles: []
min_distance: 0
epsilon: 0.01
epsilon0: 0.1
weights: {a: 2, b: 2, c: 1}
objective: time
