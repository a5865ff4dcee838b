# The paper's U-shaped OWC (Zhu et al. 2023, §5.4, Figs. 20-26) in the coupled flume. The
# paper gives the layout: a 35 m flume, the structure's back wall 27.0 m from the paddle,
# the FNPF up to the coupling region at 18 m with an overlap of half a wavelength (2.5 m),
# the SPH from 18 m to the back wall at dx = 0.008 m, an orifice of opening ratio 0.7 %
# with the damping factor 1.47. It does not give the U-OWC's dimensions, the water depth
# or the waves (they are in the experiments' report, Zhu et al., Energy 274 (2023) 127357,
# not available here). Assumed here, a REWEC3-like U-duct (Boccotti 2007) scaled to the
# flume, every value stated (docs/validation/owc_coupled.md):
#   water depth h = 0.6 m (the flume holds 0.8 m);
#   regular second-order Stokes waves T = 2.2 s (L = 4.89 m, so that the overlap is half a
#     wavelength, as the paper's), H = 0.1 m;
#   the U-duct's front wall standing on the bed at x = 26.12-26.16 m, its top 0.12 m under
#     the still water (the paper's "submerged wall");
#   the duct 0.2 m wide (x = 26.16-26.36 m);
#   the lip wall (the chamber's front wall) at x = 26.36-26.40 m, from 0.2 m above the bed
#     (z = -0.40 m) to the cover (z = 0.32 m);
#   the chamber 0.6 m wide (x = 26.40-27.00 m, the back wall the SPH domain's end), its
#     cover 0.3 m above the still water;
#   the orifice: opening ratio 0.007 of the chamber's plan area, the damping factor read as
#     the orifice's loss coefficient 1/C_d^2 = 1.47 (C_d = 0.825), incompressible air.
# The walls are 0.04 m thick, 5 dx at the paper's dx and 2 dx at the default run's; their
# faces lie on multiples of 0.04 m from the lattice's origin (x = 18, z = -0.6), midway
# between lattice sites at dx = 0.02, 0.01 and 0.008.
# The default resolution is the paper's; the runs of docs/validation/owc_coupled.md:
#   build/hywave run cases/paper/owc_coupled.yaml --out runs/owc_c02 --set sph.dx=0.02
# and with coupling.surface_particles=false for the paper's Fig. 25 (tools/owc_coupled.py).
name: owc_coupled
water_depth: 0.6
tank: {x_min: 0.0, x_max: 27.0}
time: {end: 30.0, dt: auto, cfl: 0.25}
waves: {type: stokes2, height: 0.1, period: 2.2, x_ref: 0.0, ramp_time: 4.4}
fnpf:
  domains: [{x_min: 0.0, x_max: 26.5, nx: 1217, nz: 10, sides: walls}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.9, kind: generate}
    - {x_min: 20.5, x_max: 26.5, kind: absorb}  # beyond L_b: no wall for the FNPF to reflect
  solver: {tolerance: 1.0e-8, max_iterations: 50}
  time_step: 0.01
  filter: {every: 1}
sph:
  x_min: 18.0
  x_max: 27.0
  dx: 0.008
  kernel: gaussian
coupling:
  source: fnpf
  regions: [{x_min: 18.0, x_max: 20.5}]
structures:
  - {name: front_wall, polygon: [[26.12, -0.6], [26.16, -0.6], [26.16, -0.12], [26.12, -0.12]]}
  - {name: lip, polygon: [[26.36, -0.4], [26.40, -0.4], [26.40, 0.32], [26.36, 0.32]]}
chambers:
  - name: owc
    x_min: 26.40
    x_max: 27.00
    ceiling: 0.3
    pto: {type: quadratic, opening_ratio: 0.007, discharge_coefficient: 0.825}
gauges:
  - {name: g10, x: 10.0}
  - {name: g15, x: 15.0}
  - {name: g19, x: 19.0}
  - {name: g22, x: 22.0}
  - {name: g24, x: 24.0}
  - {name: front, x: 25.8}
  - {name: duct, x: 26.26}
  - {name: ru1, x: 26.55}
  - {name: ru2, x: 26.85}
output: {gauges_every: 0.01, fields_every: 0.5, checkpoint_wall: 5}
