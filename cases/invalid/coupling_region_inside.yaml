# A coupling region in the middle of the SPH domain: a coupling region is the relaxation
# zone of an open end, so it must start at sph.x_min or end at sph.x_max.
name: coupling_region_inside
water_depth: 0.5
tank: {x_min: 0.0, x_max: 6.0}
time: {end: 1.0}
sph: {x_min: 1.0, x_max: 5.0, dx: 0.05}
coupling:
  source: still
  regions: [{x_min: 2.0, x_max: 3.0}]
