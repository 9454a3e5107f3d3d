# The paper's problem (Sec. 6; SPEC §6): two differential-drive robots swap places between two
# circular obstacles. This is the default problem of the ocp_group command.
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
min_distance: 2        # d
epsilon: 0.01          # early stop when the summed terminal error falls below this (40)
epsilon0: 0.1          # special control mode while |sigma| < epsilon0 (51)-(54)
weights: {a: 2, b: 2, c: 1}
objective: time        # minimise J = t_f + F
pmp:
  t_plus: 3.5
  psi_bounds: [-1, 1]
  time_shift_bounds: [-2, 1]
  generations: 256
direct:
  t_plus: 2.5
  dt: 0.25             # 11 nodes per control, 45 parameters
  node_bounds: [-20, 20]
  time_shift_bounds: [-0.8, 0.8]
  generations: 1024
optimizer:             # the paper's modified SOMA
  population: 32
  path_length: 8
  step: 0.22
  prt: 0.33
  alpha: 0.3
  beta: 0.2
  tournament: 7
  seed: 1
  threads: 0           # 0: all hardware threads
integrator:
  # RK4 with sample-and-hold control searches as well as CVODE at a tenth of the cost on this problem
  # (docs/paper-experiments.md); every result is verified by CVODE at rtol 1e-10 either way. It is
  # also the library's default.
  type: rk4
  rtol: 1.0e-6
  atol: 1.0e-8
  max_steps: 20000
  max_step: 0.1
  max_events: 500
  rk4_dt: 0.01
  output_dt: 0.01
  stop_check_dt: 0.01  # test the early stop every 0.01 s, as the paper's fixed step did
