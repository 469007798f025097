scenario: four_nodes_10
backend: sb3
algo: ppo
timesteps: 40960000
seed: 1
n_envs: 4
n_robots: 10
physics: exact
sensing: exact
group_by: all
mix: []
out: /work/main/runs/study_v2/.work/ideal/ppo/seed_1
resume: false
overwrite: false
checkpoint_every: 60.0
checkpoint_rollouts: 0
residual: false
residual_scale: null
bc_steps: 0
policy_memory: none
init_from: null
overrides:
  reward_preset: v2
hp_overrides:
  ppo.learning_rate: 3.085898130520769e-05
  ppo.n_steps: 128
  ppo.batch_size: 1280
  ppo.n_epochs: 20
  ppo.gae_lambda: 0.95
  ppo.clip_range: 0.1
  ppo.ent_coef: 0.0001215606743455632
  ppo.max_grad_norm: 0.3
  policy.log_std_init: -1.141062954629075
  policy.net_arch:
    pi:
    - 256
    - 256
    vf:
    - 256
    - 256
  eval.freq_timesteps: 1280000
  eval.episodes: 20
  eval.seed: 2000
  eval.stop_rule:
    min_improvement: 0.05
    min_timesteps: 20480000
    window_fraction: 0.2
hyperparams: /work/wt/campaign/training/hyperparams/ppo.yml
tuned_from: /work/main/runs/tune_ppo
workers: 0
torch_threads: 1
update_threads: 1
fast_tanh: false
fast_loop: false
no_progress: true
no_tb: false
verbose: 0
env_runners: null
ray_address: null
tuned_from_sha256: f17433b77507373325f44c7de3ca9057538fa55cfde5e43103992266934515ff
reference: potential-field
residual_gate_parked: false
residual_gate_clearance_m: null
