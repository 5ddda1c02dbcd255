# The default case of the README: the loose submerged collapse of
# configs/submerged_loose.yaml at a coarse 4 mm spacing (15 x 12 soil particles, 75 x 20
# water), 1.5 s simulated in about three minutes on 2 cores. The physics and every
# parameter are the paper's; only the resolution (and the dt it allows) differ.
case: column_collapse
name: submerged_loose_quick
tank:
  length: 0.30
  height: 0.12
  water_depth: 0.08
column:
  length: 0.06
  height: 0.048
resolution:
  dx: 0.004
  h_over_dx: 1.5
water:
  viscosity: 0.012
  sound_speed: 10
soil:
  density: 2700
  youngs_modulus: 150.0e6
  poisson_ratio: 0.3
  friction_angle_deg: 5
  dilatancy_angle_deg: 0
  flow_rule: non_associated
  volume_fraction: 0.55
  sound_speed: 215
coupling:
  conductivity: 0.005
numerics:
  dt: 8.0e-6             # soil acoustic limit 0.3 h / (c_s + v) = 8.3e-6 s at dx = 4 mm
time:
  end: 1.5
output:
  every: 0.05
checkpoint:
  every: 0.25
