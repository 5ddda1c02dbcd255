# One-dimensional consolidation (Terzaghi; issue 4; tests/validation/test_consolidation.cpp).
# A saturated soil column stands on an impermeable floor between frictionless walls,
# with 4 rows of free water above it (the drained top). At t = 0 it is loaded by a
# surcharge q on its top. The pore water first carries B q, then drains upwards. The
# excess pore pressure follows Terzaghi's series with
#   c_v = (k / gamma_w) / (1 / M' + phi_f / K_w),  B = 1 / (1 + phi_f M' / K_w),
# where M' = phi_s (K + 4 G / 3) is the skeleton's constrained modulus (the partial
# stress phi_s sigma~ is the effective stress) and K_w = rho_w c_f^2 is the numerical
# water's bulk modulus. Here M' = 1.0e6 Pa and K_w = 2.5e6 Pa, so B = 0.847 and
# c_v = 4.32e-3 m^2/s: T_v = c_v t / H^2 = 1 at t = 0.58 s.
# The water is stiffer than in the paper's cases (c_f = 50 m/s, not 10), so that it,
# not the skeleton, takes most of the load. The skeleton is soft and cohesive, so that
# it stays elastic.
# The load sits on a rigid, frictionless loading platen (soil.surcharge_mode: platen),
# which the water passes through: spread as body forces over the top rows, the heavy
# rows sank into the layer and the base pressure stalled from T_v = 0.3
# (docs/coupling.md). Validated from T_v = 0.05 to 1 (tests/validation/test_consolidation.cpp).
case: consolidation   # a soil_layer that must be under water and loaded (soil.surcharge)
name: terzaghi_consolidation
tank:
  length: 0.05           # 20 columns: the frictionless side walls disturb the top corners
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
  surcharge_mode: platen # a rigid plate on the top carries q (docs/coupling.md)
  stress_smoothing_every: 0 # each Shepard smoothing is a convolution of variance 0.28 h^2, a
                         # stress diffusivity 0.28 h^2 / (2 N dt) = 1e-2 m^2/s every N = 20
                         # steps, 2.3 c_v: the skeleton took the load faster than the water
                         # drained; this elastic layer needs no smoothing
  side_walls: free_slip
  floor: smooth
water:
  sound_speed: 50
  delta: 0.1             # the paper's, with the gradient correction: the hydrostatic form
  delta_correction: gradient # drains the pore water numerically (about phi_f delta h g /
                         # c_f = 3.3e-5 m/s, 2/3 of k: base pressure 0.60 B q at T_v = 0.2,
                         # series 0.77); the gradient form diffuses only the row-to-row
                         # ripple (without any delta: -0.4 B q at the soil's top)
  viscosity: 0.012
walls:
  water_slip: free_slip
coupling:
  conductivity: 5.0e-5
  volume_fraction_reinit_every: 1 # with K_w = 2.5e6 Pa the Eq. (19) re-initialisation every 20
                         # steps makes pressure pulses (K_w dphi / phi_f) that grow at the
                         # floor within 35 ms; every step they do not
  volume_fraction_form: summation # Eq. (19) as the paper; at this dx its lattice error is
                         # offset by the coarse column's flux deficit. Finer (dx 1.25 mm,
                         # dt 5e-6): normalised with soil.delta 0, or the column drains
                         # 18% fast (docs/coupling.md, "The lattice error of the summation")
numerics:
  dt: 1.0e-5             # water acoustic limit 0.3 h / c_f = 2.25e-5 s
time:
  end: 0.6
output:
  every: 0.02
