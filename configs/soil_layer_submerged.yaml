# A submerged soil layer at rest on a rough floor: the mixture's initial state must hold
# (issue 4). After 0.5 s the water pressure is hydrostatic within 1%, the partial
# effective stress phi_s sigma~_yy at depth d is within 3% of -phi_s (rho~_s - rho~_w) g d,
# and neither phase has drifted more than 0.1 dx. Table 1 soil, theta = 25 deg, dense k.
case: soil_layer
name: soil_layer_submerged
tank:
  length: 0.1
  height: 0.08
  water_depth: 0.06
column:
  height: 0.04           # layer thickness
resolution:
  dx: 0.0025
  h_over_dx: 1.5
soil:
  density: 2650
  youngs_modulus: 150.0e6
  poisson_ratio: 0.3
  friction_angle_deg: 25
  dilatancy_angle_deg: 0
  flow_rule: non_associated
  volume_fraction: 0.60
  sound_speed: 215
coupling:
  conductivity: 5.0e-5
water:
  viscosity: 0.012
numerics:
  dt: 5.0e-6             # soil acoustic limit 0.3 h / (c_s + v) = 5.2e-6 s
time:
  end: 0.5
output:
  every: 0.05
