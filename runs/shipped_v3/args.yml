scenario: four_nodes_10
backend: sb3
algo: ppo
timesteps: 1000000
seed: 0
n_envs: 4
n_robots: 10
mix:
- square_10
- four_nodes_10:20
out: /work/retrain/shipped
resume: false
overwrite: false
residual: true
residual_scale: 0.3
bc_steps: 0
init_from: /work/retrain/shipped_base/best_model.zip
overrides:
  distance_weight: 4
  collision_weight: 20
  near_miss_weight: 3
hp_overrides:
  eval.episodes: 30
  residual.gate_parked: true
hyperparams: training/hyperparams/ppo.yml
workers: 0
torch_threads: 1
no_progress: true
no_tb: false
verbose: 0
env_runners: null
ray_address: null
reference: potential-field
residual_gate_parked: true
residual_gate_clearance_m: 0.0
