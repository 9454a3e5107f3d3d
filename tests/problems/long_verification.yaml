# One robot and a 900 s horizon with no search to speak of: the verification and the writing of
# ~90000 trajectory rows take about a second after the search ends, time for a signal to arrive.
robots:
  - {name: r1, model: double_integrator, initial: [0, 0, 0, 0], target: [1, 0, 0, 0],
     control_lower: [-1, -1], control_upper: [1, 1]}
obstacles: []
min_distance: 0
epsilon: 0.01
epsilon0: 0.1
weights: {a: 1, b: 1, c: 1}
objective: time
pmp:
  t_plus: 900
  time_shift_bounds: [0, 0]
  generations: 0
optimizer:
  population: 2
  tournament: 1
integrator:
  type: rk4
  rk4_dt: 0.01
