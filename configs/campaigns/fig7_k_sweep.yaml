# The paper's Fig. 7: the dense column (phi_s0 = 0.60, theta = 25 deg) at t = 2 s for
# hydraulic conductivities from 5e-3 down to 5e-5 m/s, at the paper's resolution.
# About 95 minutes a case on one core (two side by side on 2 cores); run it with
#   build/mixsph jobs run configs/campaigns/fig7_k_sweep.yaml --workers 2
# or on a cluster with `build/mixsph jobs slurm ... --submit` (docs/jobs.md). Then
#   /usr/bin/python3 tools/plot_profiles.py --campaign configs/campaigns/fig7_k_sweep.yaml --times 2 --out fig7.png
campaign: fig7_k_sweep
root: runs/fig7_k_sweep
base: ../submerged_dense.yaml
defaults:
  set: {time.end: 2.0, output.every: 0.05}
  threads: 1
  retries: 1
sweep:
  coupling.conductivity: [5.0e-3, 1.0e-3, 5.0e-4, 1.0e-4, 5.0e-5]
slurm: {time_minutes: 240, signal_seconds: 300, throttle: 5}
