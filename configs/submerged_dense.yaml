# Submerged granular column collapse, dense packing (the paper's slow regime, Figs. 7-9):
# phi_s0 = 0.60, theta = 25 deg, k = 5e-5 m/s (Fig. 8; the Fig. 7 sweep from 5e-3 down to
# 5e-5 by --set coupling.conductivity=...), the rest as Table 1. Column 0.06 m x 0.042 m.
# The collapse takes tens of seconds: 20 s is 8 million steps at the paper's dt; run it
# as a long job (it checkpoints every 0.5 s simulated and every 30 wall minutes, and
# resumes where it stopped when the same command is run again).
case: column_collapse
name: submerged_dense
tank:
  length: 0.30
  height: 0.12
  water_depth: 0.08
column:
  length: 0.06           # L_i
  height: 0.042          # H_i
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
  delta_correction: gradient # the default hydrostatic form diffuses the pore pressure
                         # like a conductivity phi_f delta h g / c_f = 7.4e-5 m/s here,
                         # 1.5 times this k (3 times at dx = 2.5 mm): the column's suction
                         # would be a numerical artefact's; the gradient form leaves a
                         # smooth pore pressure alone (docs/water.md, docs/validation.md)
soil:
  density: 2700
  youngs_modulus: 150.0e6
  poisson_ratio: 0.3
  friction_angle_deg: 25
  dilatancy_angle_deg: 0
  cohesion: 0
  flow_rule: non_associated
  volume_fraction: 0.60
  sound_speed: 215
  artificial_viscosity_alpha: 0.1
  delta: 0.1
coupling:
  conductivity_model: constant
  conductivity: 5.0e-5
  volume_fraction_reinit_every: 20
walls:
  repulsion_strength: 0.01   # D; r0 = dx
numerics:
  dt: 2.5e-6             # the paper's; soil acoustic limit 0.3 h / (c_s + v) = 2.6e-6 s
time:
  end: 20.0
output:
  every: 0.05
checkpoint:
  every: 0.5
