# The paper's Fig. 10, dry series: deposit slope H_f/L_f against the initial aspect
# ratio H_i/L_i from 0.25 to 2 (L_i = 0.06 m, H_i swept), dry, theta = 25 deg; 1 s is past the stop of the tallest column.
# The tank is made 0.5 m long and 0.2 m high so the tallest column's runout fits.
#   build/mixsph jobs run configs/campaigns/fig10_dry.yaml --workers 2
#   /usr/bin/python3 tools/plot_fig10.py --campaign dry configs/campaigns/fig10_dry.yaml \
#       --campaign loose configs/campaigns/fig10_loose.yaml --campaign dense configs/campaigns/fig10_dense.yaml --out fig10.png
campaign: fig10_dry
root: runs/fig10_dry
base: ../dry_column.yaml
defaults:
  set: {tank.length: 0.5, tank.height: 0.2, tank.water_depth: 0.0, time.end: 1.0, output.every: 0.05}
  threads: 1
  retries: 1
sweep:
  column.height: [0.015, 0.03, 0.06, 0.09, 0.12]
slurm: {time_minutes: 240, signal_seconds: 300, throttle: 5}
