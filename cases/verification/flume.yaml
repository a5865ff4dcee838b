# Regular-wave flume for the absorbing zone: the paper's 40 m tank (d = 0.66 m, Stokes-2
# H = 0.1 m, T = 2 s, generation 0-4 m, absorption 35-40 m) with 41 gauges every 0.2 m over
# 26-34 m. The reflection coefficient of the absorbing zone follows from a least-squares
# split of the first harmonic into incident and reflected waves (tools/wavemetrics.py
# --reflection); the wave height along the tank from the envelope.
name: flume
water_depth: 0.66
tank: {x_min: 0.0, x_max: 40.0}
time: {end: 40.0, dt: 0.01}
waves: {type: stokes2, height: 0.1, period: 2.0, ramp_time: 4.0}
fnpf:
  domains: [{x_min: 0.0, x_max: 40.0, nx: 2400, nz: 10}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 35.0, x_max: 40.0, kind: absorb}
gauges:
  - {name: r00, x: 26.0}
  - {name: r01, x: 26.2}
  - {name: r02, x: 26.4}
  - {name: r03, x: 26.6}
  - {name: r04, x: 26.8}
  - {name: r05, x: 27.0}
  - {name: r06, x: 27.2}
  - {name: r07, x: 27.4}
  - {name: r08, x: 27.6}
  - {name: r09, x: 27.8}
  - {name: r10, x: 28.0}
  - {name: r11, x: 28.2}
  - {name: r12, x: 28.4}
  - {name: r13, x: 28.6}
  - {name: r14, x: 28.8}
  - {name: r15, x: 29.0}
  - {name: r16, x: 29.2}
  - {name: r17, x: 29.4}
  - {name: r18, x: 29.6}
  - {name: r19, x: 29.8}
  - {name: r20, x: 30.0}
  - {name: r21, x: 30.2}
  - {name: r22, x: 30.4}
  - {name: r23, x: 30.6}
  - {name: r24, x: 30.8}
  - {name: r25, x: 31.0}
  - {name: r26, x: 31.2}
  - {name: r27, x: 31.4}
  - {name: r28, x: 31.6}
  - {name: r29, x: 31.8}
  - {name: r30, x: 32.0}
  - {name: r31, x: 32.2}
  - {name: r32, x: 32.4}
  - {name: r33, x: 32.6}
  - {name: r34, x: 32.8}
  - {name: r35, x: 33.0}
  - {name: r36, x: 33.2}
  - {name: r37, x: 33.4}
  - {name: r38, x: 33.6}
  - {name: r39, x: 33.8}
  - {name: r40, x: 34.0}
output: {gauges_every: 0.02, fields_every: 0}
