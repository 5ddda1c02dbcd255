# 2D dam break after Martin & Moyce (1952), column a = 2.25 in = 0.05715 m, n^2 = 2:
# a water column a wide and 2a high released at t = 0 in a dry tank. The surge front
# x(t) is compared with the experiment in Z = x/a against T = t sqrt(2 g / a).
# dx = a/40 (3200 water particles): finishes in about a minute on 2 cores.
case: dam_break
name: dam_break
tank:
  length: 0.4            # long enough that the front never reaches the far wall by T = 3
  height: 0.2
  water_depth: 0.0       # dry bed
column:
  length: 0.05715        # a
  height: 0.1143         # 2a
resolution:
  dx: 0.00142875         # a / 40
  h_over_dx: 1.5
water:
  density: 1000
  viscosity: 0.001       # ordinary water, as in the experiment
  sound_speed: 25        # >= 10 x the largest speed, sqrt(2 g 2a) = 1.5 m/s
  gamma: 7
  artificial_viscosity_alpha: 0.1
  delta: 0.1
walls:
  water_slip: no_slip
numerics:
  dt: 2.4e-5             # 0.3 h / (c + v_max) = 2.43e-5 s
time:
  end: 0.25              # T = 4.6
output:
  every: 0.005
