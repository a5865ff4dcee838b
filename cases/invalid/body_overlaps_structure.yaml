# A floating box whose outline runs into a fixed pile: a body stays a kernel support clear
# of every structure (and of every other body) over every pose its motion reaches.
name: body_overlaps_structure
water_depth: 0.5
tank: {x_min: 0.0, x_max: 2.0}
time: {end: 1.0}
sph: {x_min: 0.0, x_max: 2.0, dx: 0.01}
structures:
  - {name: pile, polygon: [[1.2, -0.3], [1.3, -0.3], [1.3, 0.2], [1.2, 0.2]]}
bodies:
  - name: box
    density: 500
    polygon: [[1.0, -0.1], [1.25, -0.1], [1.25, 0.1], [1.0, 0.1]]
    motion: heave
