# Laminar open-channel flow started from rest (validation of the water's viscous
# stress, the paper's Eq. (18), and the no-slip floor): a layer of viscous water H deep on a rough
# floor, periodic along x, driven from t = 0 by a hydraulic gradient i (a body force
# i g). Its velocity follows the series solution of the diffusion equation,
#   u(y, t) = (g i / nu) [H y - y^2 / 2 - sum_n 2 / (H l_n^3) sin(l_n y) exp(-nu l_n^2 t)],
#   l_n = (2n + 1) pi / (2H),
# and tends to the half-parabola with u(H) = g i H^2 / (2 nu) at the free surface.
# mu = 1 Pa s (nu = 1e-3 m^2/s) makes the diffusion time 4 H^2 / (pi^2 nu) = 0.16 s.
# The artificial viscosity is off: its alpha h c / 8 would add 25% to nu here.
# water.viscous_form: morris. The velocity-gradient form (Eq. (18) as written) cannot see
# a velocity that alternates from row to row, and without artificial viscosity that
# mode grows from the floor (docs/water.md): rows 1 and 3 then run at -0.03 and
# +0.008 m/s where the series has 0.014 and 0.030 by t = 0.5 s.
case: hydrostatic_tank
name: open_channel
tank:
  length: 0.012          # 12 particles: the period
  height: 0.03
  water_depth: 0.02
  x_boundary: periodic
  hydraulic_gradient: 0.05
resolution:
  dx: 0.001
  h_over_dx: 2.0         # as the hydrostatic tank: the square lattice stays put at 2
water:
  viscosity: 1.0
  sound_speed: 10
  artificial_viscosity_alpha: 0
  delta: 0.1
  viscous_form: morris
numerics:
  dt: 5.0e-5
time:
  end: 0.5
output:
  every: 0.05
