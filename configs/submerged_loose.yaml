# Submerged granular column collapse, loose packing (the paper's quick regime, Figs. 3-6):
# Table 1 soil with phi_s0 = 0.55 and the reduced apparent friction angle theta = 5 deg
# (the 8 deg variant: --set soil.friction_angle_deg=8), k = 0.005 m/s, mu = 0.012 Pa s,
# plastically incompressible flow (|psi| < 0.1 deg). Column 0.06 m x 0.048 m at
# dx = 1.25 mm (48 x 38 = 1824 soil particles) in a tank 0.30 m long filled 0.08 m deep
# (240 x 64 = 15,360 water particles, the column's pores included).
case: column_collapse
name: submerged_loose
tank:
  length: 0.30
  height: 0.12
  water_depth: 0.08
column:
  length: 0.06           # L_i
  height: 0.048          # H_i
resolution:
  dx: 0.00125
  h_over_dx: 1.5
water:
  density: 1000
  viscosity: 0.012
  sound_speed: 10        # B = rho0 c_f^2 / 7 = 1.4285e4 Pa
  artificial_viscosity_alpha: 0.1
  artificial_viscosity_beta: 0
  delta: 0.1
soil:
  density: 2700
  youngs_modulus: 150.0e6
  poisson_ratio: 0.3
  friction_angle_deg: 5
  dilatancy_angle_deg: 0
  cohesion: 0
  flow_rule: non_associated
  volume_fraction: 0.55
  sound_speed: 215
  artificial_viscosity_alpha: 0.1
  delta: 0.1
coupling:
  conductivity_model: constant
  conductivity: 0.005
  volume_fraction_reinit_every: 20
walls:
  repulsion_strength: 0.01   # D; r0 = dx
numerics:
  dt: 2.5e-6             # the paper's; soil acoustic limit 0.3 h / (c_s + v) = 2.6e-6 s
time:
  end: 2.0
output:
  every: 0.02
checkpoint:
  every: 0.1
