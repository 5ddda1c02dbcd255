# A coarse Fig. 10 dry series (dx = 2.5 mm, twice the paper's spacing): five aspect
# ratios from 0.25 to 2 in a few minutes on 2 cores. docs/validation.md shows its result.
#   build/mixsph jobs run configs/campaigns/fig10_dry_quick.yaml --workers 2
#   /usr/bin/python3 tools/plot_fig10.py --campaign dry configs/campaigns/fig10_dry_quick.yaml --out fig10_dry.png
campaign: fig10_dry_quick
root: runs/fig10_dry_quick
base: ../dry_column.yaml
defaults:
  set: {tank.length: 0.5, tank.height: 0.2, resolution.dx: 0.0025, numerics.dt: 5.0e-6,
        time.end: 1.0, output.every: 0.05}
  threads: 1
  retries: 1
sweep:
  column.height: [0.015, 0.03, 0.06, 0.09, 0.12]
slurm: {time_minutes: 60, signal_seconds: 120, throttle: 5}
