scenario: four_nodes_10
backend: sb3
algo: ppo
timesteps: 2000000
seed: 0
n_envs: 4
n_robots: 10
physics: exact
sensing: exact
group_by: all
mix: []
out: /work/main/runs/tune_ppo/trials/trial_0041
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
  eval.freq_timesteps: 200000
  ppo.learning_rate: 1.4088291455249061e-05
  ppo.n_steps: 128
  ppo.batch_size: 640
  ppo.n_epochs: 20
  ppo.gae_lambda: 0.95
  ppo.clip_range: 0.1
  ppo.ent_coef: 3.2684571368341484e-06
  ppo.max_grad_norm: 2.0
  policy.log_std_init: -0.8785801629695669
  policy.net_arch:
    pi:
    - 256
    - 256
    vf:
    - 256
    - 256
  eval.seed: 1000
  eval.episodes: 10
hyperparams: /work/wt/campaign/training/hyperparams/ppo.yml
tuned_from: null
workers: 0
torch_threads: 1
update_threads: 1
fast_tanh: false
fast_loop: false
no_progress: true
no_tb: true
verbose: 0
env_runners: null
ray_address: null
reference: potential-field
residual_gate_parked: false
residual_gate_clearance_m: null
