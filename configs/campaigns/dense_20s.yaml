# The paper's Fig. 8 run: 20 s of the dense column (configs/submerged_dense.yaml) at the
# paper's resolution, with the soil sub-stepped inside the water's step (numerics.substeps:
# auto, 19 soil steps a water step; docs/coupling.md, "Multi-rate stepping"). About 270 wall
# seconds per simulated second on 2 threads (docs/performance.md): a 90-minute job that
# checkpoints every 0.5 s simulated and resumes where it stopped. Run it with
#   build/mixsph jobs run configs/campaigns/dense_20s.yaml
# then
#   /usr/bin/python3 tools/plot_profiles.py --campaign configs/campaigns/dense_20s.yaml --times 2,5,10,20 --out dense_20s.png
campaign: dense_20s
root: runs/dense_20s
base: ../submerged_dense.yaml
defaults:
  set: {numerics.substeps: auto}
  threads: 2
  retries: 2
slurm: {time_minutes: 240, signal_seconds: 300, throttle: 1}
cases:
  - name: dense_k5e-5
    set: {time.end: 20.0}
