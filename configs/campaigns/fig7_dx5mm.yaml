# The paper's Fig. 7 at four times its spacing (dx = 5 mm): the dense column at t = 2 s
# for five conductivities. About 5 minutes a case on one core (the paper's resolution,
# configs/campaigns/fig7_k_sweep.yaml, is about 2 hours a case). docs/validation.md
# shows its result.
#   build/mixsph jobs run configs/campaigns/fig7_dx5mm.yaml --workers 2
#   /usr/bin/python3 tools/plot_profiles.py --campaign configs/campaigns/fig7_dx5mm.yaml --times 2 --label-key coupling.conductivity --out fig7.png
campaign: fig7_dx5mm
root: runs/fig7_dx5mm
base: ../submerged_dense.yaml
defaults:
  set: {resolution.dx: 0.005, numerics.dt: 1.0e-5, time.end: 2.0, output.every: 0.1,
        checkpoint.every: 0.5}
  threads: 1
  retries: 1
sweep:
  coupling.conductivity: [5.0e-3, 1.0e-3, 5.0e-4, 1.0e-4, 5.0e-5]
slurm: {time_minutes: 30, signal_seconds: 60, throttle: 5}
