# Steady seepage through a soil layer (issue 4): Darcy's law, q = k i.
# The tank is periodic along x, so the water can flow through the layer for ever; a
# hydraulic gradient i drives it as a body force i g on the water (a head drop of i per
# metre; in a periodic tank no pressure difference can). The layer fills the water's
# depth, rests on a rough floor and holds the drag the flow puts on it by its shear
# stiffness, so it stays put. In the steady state the superficial velocity of the
# water in the layer's interior, phi_f (v_f - v_s), equals k i.
case: soil_layer
name: seepage_channel
tank:
  length: 0.025          # 10 particles: the period
  height: 0.04
  water_depth: 0.03      # the water fills the layer's pores, no clear water above
  x_boundary: periodic
  hydraulic_gradient: 0.2
column:
  height: 0.03           # 12 rows
resolution:
  dx: 0.0025
  h_over_dx: 1.5
soil:
  density: 2650
  youngs_modulus: 150.0e6
  poisson_ratio: 0.3
  friction_angle_deg: 25
  volume_fraction: 0.60
  sound_speed: 215
coupling:
  conductivity: 1.0e-3
water:
  viscosity: 0.012
numerics:
  dt: 5.0e-6             # soil acoustic limit 0.3 h / (c_s + v) = 5.2e-6 s
time:
  end: 0.2
output:
  every: 0.01
