# expect-path: refine.screen_probe_iterations
# expect-text: screen_probe_iterations must be in [0, 1000000]
robots:
  - name: r1
    model: differential_drive
    initial: [0, 0, 0]
    target: [10, 10, 0]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r2
    model: differential_drive
    initial: [10, 10, 0]
    target: [0, 0, 0]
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
pmp:
  t_plus: 3.5
  time_shift_bounds: [-2, 1]
direct:
  t_plus: 2.5
  dt: 0.25
optimizer:
  population: 32
integrator:
  type: cvode
refine:
  screen_probe_iterations: -5  # <-- error
