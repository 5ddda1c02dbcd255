# A dry soil layer at rest on a rough floor: the geostatic state must hold. After 0.5 s
# the vertical stress at depth d is -rho g d (rho the bulk, i.e. partial, density) and
# no particle has moved more than 0.1 dx (issue 3). Table 1 soil, theta = 25 deg.
# The layer is periodic along x: an unbounded layer, the textbook geostatic state.
# Between the walls that confine (`--set tank.x_boundary=walls`) the rows hold within
# 0.4% of geostatic too (with `soil.stress_smoothing: shepard` the rows next
# to the rough floor drifted to +5% by 0.5 s, driven by the lateral stress ratchet that
# docs/soil.md explains).
case: soil_layer
name: soil_layer_dry
tank:
  length: 0.1
  height: 0.06
  water_depth: 0.0
  x_boundary: periodic   # 40 dx
column:
  height: 0.04           # layer thickness
resolution:
  dx: 0.0025
  h_over_dx: 1.5
soil:
  density: 2700
  youngs_modulus: 150.0e6
  poisson_ratio: 0.3
  friction_angle_deg: 25
  dilatancy_angle_deg: 0
  flow_rule: non_associated
  volume_fraction: 0.55
  sound_speed: 215
numerics:
  dt: 5.0e-6             # soil acoustic limit 0.3 h / (c_s + v) = 5.2e-6 s
time:
  end: 0.5
output:
  every: 0.05
