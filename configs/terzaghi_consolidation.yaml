# NOT VALIDATED: this case reproduces the open finding of docs/coupling.md
# ("Terzaghi consolidation"); the drainage runs 1.5-2x faster than the series below
# and the top corners slide down the walls. It is shipped so that the finding can be
# rerun: `mixsph run configs/terzaghi_consolidation.yaml --out runs/terzaghi`.
#
# One-dimensional consolidation (Terzaghi; issue 4): a saturated soil column on an
# impermeable floor between frictionless walls, 4 rows of free water above it (the
# drained top), loaded suddenly at t = 0 by a surcharge q on its top. The pore water
# first carries B q, then drains upwards; the excess pore pressure and the settlement
# follow Terzaghi's series with
#   c_v = (k / gamma_w) / (1 / M' + phi_f / K_w),  B = 1 / (1 + phi_f M' / K_w),
# M' = phi_s (K + 4 G / 3) the skeleton's constrained modulus (the partial stress
# phi_s sigma~ is the effective stress), K_w = rho_w c_f^2 the numerical water's bulk
# modulus. Here M' = 1.0e6 Pa, K_w = 2.5e6 Pa: B = 0.847, c_v = 4.32e-3 m^2/s, so
# T_v = c_v t / H^2 = 1 at t = 0.58 s. The water is stiffer than in the paper's cases
# (c_f = 50 m/s, not 10) so that it, not the skeleton, takes most of the load, and
# the skeleton is soft and cohesive so that it stays elastic (docs/coupling.md).
case: soil_layer
name: terzaghi_consolidation
tank:
  length: 0.02
  height: 0.08
  water_depth: 0.06
column:
  height: 0.05           # the soil column, H (drainage path: single drainage)
resolution:
  dx: 0.0025
  h_over_dx: 1.5
soil:
  density: 2650
  youngs_modulus: 1.35e6 # M = E (1 - nu) / ((1 + nu)(1 - 2 nu)) = 1.818e6, M' = 1.0e6 Pa
  poisson_ratio: 0.3
  k0: 0.4286             # nu / (1 - nu): the elastic at-rest state
  friction_angle_deg: 30
  cohesion: 5000         # keeps the loaded skeleton elastic (F < 0 with a margin of 4 kPa)
  volume_fraction: 0.55
  sound_speed: 26        # sqrt(M / rho~_s)
  surcharge: 10000       # q, Pa: 1% strain at the end
  surcharge_ramp: 0.01   # a smooth rise over 10 ms (3 periods of the undrained wave), T_v = 0.017
  side_walls: free_slip
  floor: smooth
water:
  sound_speed: 50
  viscosity: 0.012
walls:
  water_slip: free_slip
coupling:
  conductivity: 5.0e-5
  volume_fraction_reinit_every: 1 # with K_w = 2.5e6 Pa the P-19 re-initialisation every 20
                         # steps makes pressure pulses (K_w dphi / phi_f) that grow at the
                         # floor within 35 ms; every step they do not
numerics:
  dt: 1.0e-5             # water acoustic limit 0.3 h / c_f = 2.25e-5 s
time:
  end: 0.6
output:
  every: 0.02
