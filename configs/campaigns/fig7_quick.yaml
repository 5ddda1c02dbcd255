# A coarse Fig. 7 (dx = 5 mm, 0.5 s) for trying the queue: three cases, about half a
# minute each on one core. The walk-through in docs/jobs.md uses it.
campaign: fig7_quick
root: runs/fig7_quick
base: ../submerged_dense.yaml
defaults:
  set: {resolution.dx: 0.005, numerics.dt: 1.0e-5, time.end: 0.5, output.every: 0.05,
        checkpoint.every: 0.05}
  threads: 1
  retries: 1
sweep:
  coupling.conductivity: [5.0e-3, 5.0e-4, 5.0e-5]
slurm: {time_minutes: 10, signal_seconds: 60, throttle: 3}
