# The paper's Fig. 10, loose series, at four times its spacing (dx = 5 mm): deposit
# slope H_f/L_f against H_i/L_i = 0.5 ... 2 (a = 0.25 would leave fewer than 4
# particles across the column at this spacing), loose (phi_s0 = 0.55, theta = 5 deg, k = 5e-3),
# fully submerged, at t = 1.5 s. About 10 minutes a case on one core; the paper's
# resolution is configs/campaigns/fig10_loose.yaml. docs/validation.md shows its result.
#   build/mixsph jobs run configs/campaigns/fig10_loose_dx5mm.yaml --workers 2
#   /usr/bin/python3 tools/plot_fig10.py --campaign loose configs/campaigns/fig10_loose_dx5mm.yaml --out fig10_loose.png
campaign: fig10_loose_dx5mm
root: runs/fig10_loose_dx5mm
base: ../submerged_loose.yaml
defaults:
  set: {tank.length: 0.5, tank.height: 0.2, tank.water_depth: 0.15, resolution.dx: 0.005,
        numerics.dt: 1.0e-5, time.end: 1.5, output.every: 0.1, checkpoint.every: 0.5}
  threads: 1
  retries: 1
sweep:
  column.height: [0.03, 0.06, 0.09, 0.12]
slurm: {time_minutes: 60, signal_seconds: 120, throttle: 4}
