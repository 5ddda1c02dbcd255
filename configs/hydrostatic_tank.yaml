# Still water in a tank: the pressure at the floor must stay rho g H and the water at
# rest. Validates the EOS, the generalised wall condition and the delta-SPH term
# (Fourtakas form: it must not drive flow in a hydrostatic tank).
case: hydrostatic_tank
name: hydrostatic_tank
tank:
  length: 0.1
  height: 0.12
  water_depth: 0.08
resolution:
  dx: 0.0025
  # h/dx = 2, not the paper's 1.5: at 1.5 the initial square lattice is not the stable
  # packing under hydrostatic compression and rearranges (columns slide half a spacing;
  # peak speeds 3-6e-3 m/s at 0.6-0.8 s, then decaying). See docs/validation.md.
  h_over_dx: 2.0
water:
  density: 1000
  viscosity: 0.012
  sound_speed: 10
  artificial_viscosity_alpha: 0.1
  delta: 0.1
numerics:
  dt: 1.0e-4             # acoustic limit 0.3 h / (c + v_max) = 1.33e-4 s here
time:
  end: 1.0
output:
  every: 0.05
