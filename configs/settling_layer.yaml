# Seepage through a soil layer (issue 4): a stress-free layer of soil (phi_s = 0.55)
# suspended in still water settles, and the water it displaces must pass up through it.
# In the layer's frame this is upward seepage under the head gradient that its
# submerged weight sets, i = phi_s (rho~_s - rho~_w) / rho~_w; the tank being closed
# below, the Darcy flux through the layer would equal its settling speed if the water
# were incompressible. It is not: the water under the layer compresses as it takes up
# the layer's weight, so the layer rings and then sinks at 1.3 k i, while the water
# passes through it, relative to it, at k i = 9.35e-4 m/s for k = 1e-3 m/s
# (tests/validation/test_seepage.cpp measures 0.944 k i).
case: soil_layer
name: settling_layer
tank:
  length: 0.05
  height: 0.12
  water_depth: 0.10
column:
  base: 0.04             # the layer hangs in the water between y = 0.04 and 0.07 m
  height: 0.03
resolution:
  dx: 0.0025
  h_over_dx: 1.5
water:
  viscosity: 0.012
walls:
  water_slip: free_slip  # no wall friction on the water passing the layer
soil:
  density: 2700
  volume_fraction: 0.55
  initial_stress: zero   # the drag carries the weight, not a skeleton
  cohesion: 1000         # holds the layer together: without it the heavy suspension over
                         # clear water fingers (Rayleigh-Taylor) instead of settling whole
  side_walls: free_slip
coupling:
  conductivity: 1.0e-3
numerics:
  dt: 5.0e-6
time:
  end: 0.2
output:
  every: 0.01
