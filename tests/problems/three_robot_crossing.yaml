# Three differential-drive robots; r1 and r3 swap places along the x axis, r2 waits at its target.
# Driven straight at full speed (--evaluate with every node at 10), r1 and r3 reach their targets
# at t = 1 s and pass through each other at t = 0.5 s: targets reached, constraint broken.
robots:
  - {name: r1, model: differential_drive, initial: [0, 0, 0], target: [10, 0, 0],
     control_lower: [-10, -10], control_upper: [10, 10]}
  - {name: r2, model: differential_drive, initial: [0, 5, 0], target: [0, 5, 0],
     control_lower: [-10, -10], control_upper: [10, 10]}
  - {name: r3, model: differential_drive, initial: [10, 0, 3.141592653589793], target: [0, 0, 3.141592653589793],
     control_lower: [-10, -10], control_upper: [10, 10]}
obstacles: []
min_distance: 1.5
epsilon: 0.01
epsilon0: 0.1
weights: {a: 2, b: 2, c: 1}
objective: time
direct:
  t_plus: 1.5
  dt: 0.25
  time_shift_bounds: [-0.4, 0.4]
integrator:
  type: rk4
  rk4_dt: 0.01
  stop_check_dt: 0.01
