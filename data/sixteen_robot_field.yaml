# 16 robots crossing an irregular field of 8 obstacles (bench/scale_layouts.py, field_16_2)
robots:
  - name: r1
    model: differential_drive
    initial: [30.5359, 3.6133, 1.6860]
    target: [3.2266, 25.9157, 0.6177]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r2
    model: differential_drive
    initial: [28.0628, 5.7803, 1.0285]
    target: [0.2335, 1.8840, 2.6858]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r3
    model: differential_drive
    initial: [1.6894, 3.5959, 1.7431]
    target: [27.5694, 26.7673, 2.0458]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r4
    model: differential_drive
    initial: [27.0405, 16.2768, 2.4075]
    target: [3.4716, 4.8494, -2.5866]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r5
    model: differential_drive
    initial: [29.9588, 30.6475, 0.7498]
    target: [2.3587, 29.7018, 0.2294]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r6
    model: differential_drive
    initial: [1.6111, 12.5293, -1.6536]
    target: [28.6402, 20.7318, 2.6527]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r7
    model: differential_drive
    initial: [30.6072, 8.5804, 0.2206]
    target: [3.2208, 16.6495, -1.5266]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r8
    model: differential_drive
    initial: [30.6102, 25.1682, 0.3712]
    target: [0.0651, 16.7927, -1.4635]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r9
    model: differential_drive
    initial: [30.3768, 0.7903, 1.2665]
    target: [3.3294, 22.1206, -0.2481]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r10
    model: differential_drive
    initial: [28.0101, 9.9002, -2.1015]
    target: [0.8848, 27.0910, -0.3266]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r11
    model: differential_drive
    initial: [0.6364, 10.3504, -2.6308]
    target: [27.4238, 13.1229, 0.7666]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r12
    model: differential_drive
    initial: [27.9794, 24.1529, 2.3500]
    target: [3.3669, 10.8701, -2.9478]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r13
    model: differential_drive
    initial: [30.2638, 27.3370, 0.7972]
    target: [2.2461, 6.9127, 1.2100]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r14
    model: differential_drive
    initial: [1.4585, 24.7341, 2.9483]
    target: [29.7563, 18.9003, -1.4924]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r15
    model: differential_drive
    initial: [3.3235, 1.5627, -0.6122]
    target: [27.4910, 0.6362, 1.5205]
    control_lower: [-10, -10]
    control_upper: [10, 10]
  - name: r16
    model: differential_drive
    initial: [27.0678, 30.4123, -2.5610]
    target: [1.6301, 20.2598, -0.0046]
    control_lower: [-10, -10]
    control_upper: [10, 10]
obstacles:
  - {center: [12.6248, 15.6419], radius: 0.8315}
  - {center: [9.1980, 7.8078], radius: 1.0994}
  - {center: [12.3770, 21.1463], radius: 1.1772}
  - {center: [18.3538, 19.3534], radius: 0.6771}
  - {center: [19.2356, 23.7113], radius: 0.7618}
  - {center: [7.8499, 16.6977], radius: 1.2328}
  - {center: [17.7220, 15.1773], radius: 1.2460}
  - {center: [21.6935, 11.7546], radius: 1.0972}
min_distance: 1.5
epsilon: 0.01
epsilon0: 0.1
weights: {a: 2, b: 2, c: 1}
objective: time
