# Collapse of a column of aluminium bars (Bui, Fukagawa, Sako & Ohno 2008): the classic
# benchmark for elastic-perfectly plastic SPH soil. L_i = 0.2 m, H_i = 0.1 m, dry.
case: column_collapse
name: bui2008_aluminium
tank:
  length: 0.6
  height: 0.15
  water_depth: 0.0
column:
  length: 0.2
  height: 0.1
resolution:
  dx: 0.002              # Bui et al. used 2 mm (5000 particles)
  h_over_dx: 1.5
soil:
  density: 2650
  youngs_modulus: 0.84e6
  poisson_ratio: 0.3
  friction_angle_deg: 19.8
  dilatancy_angle_deg: 0
  cohesion: 0
  flow_rule: non_associated
  volume_fraction: 0.8    # the bars' packing; enters only the bulk density
  sound_speed: 21         # P-wave speed sqrt((K + 4G/3) / rho~) = 20.7 m/s
  floor: rough
  floor_friction_angle_deg: 19.8   # a Coulomb floor at the bars' own angle: the floor is at
                                   # least as rough as the bars (docs/soil.md, "Option: a Coulomb floor")
  side_walls: free_slip
  hourglass_viscosity: 0.1         # damps the row-alternating velocity mode the SPH gradient
                                   # cannot see; without it the runout is set by alpha (docs/soil.md)
  stress_smoothing_every: 0        # not needed with the hourglass control; on a step schedule
                                   # it made the runout depend on dt
numerics:
  dt: 4.0e-5             # soil acoustic limit 0.3 h / (c_s + v_max) = 4.02e-5 s
time:
  end: 1.0
output:
  every: 0.02
