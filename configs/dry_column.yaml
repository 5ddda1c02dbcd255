# Dry granular column collapse (the paper's Fig. 2 and the dry series of Fig. 10): a
# column of Table 1 soil, theta = 25 deg, released at t = 0 against the left wall.
# Flow rule variants by --set: soil.flow_rule=associated, or non_associated with
# soil.dilatancy_angle_deg = 0, 1, 2.61, 5.
case: column_collapse
name: dry_column
tank:
  length: 0.30
  height: 0.12
  water_depth: 0.0
column:
  length: 0.06           # L_i
  height: 0.048          # H_i (48 x 38 particles at dx = 1.25 mm: the paper's 1824)
resolution:
  dx: 0.00125
  h_over_dx: 1.5
soil:
  density: 2700
  youngs_modulus: 150.0e6
  poisson_ratio: 0.3
  friction_angle_deg: 25
  dilatancy_angle_deg: 0
  cohesion: 0
  flow_rule: non_associated
  volume_fraction: 0.55
  sound_speed: 215
  floor: rough
  side_walls: free_slip
walls:
  repulsion_strength: 0.01
numerics:
  dt: 2.5e-6             # the paper's; soil acoustic limit 0.3 h / (c_s + v) = 2.6e-6 s
time:
  end: 0.5               # about 7 sqrt(H_i / g): the deposit has stopped
output:
  every: 0.01
checkpoint:
  every: 0.05
