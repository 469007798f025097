n_copies: 4
physics: exact
sensing: exact
reference: potential-field
ppo:
  n_steps: 128
  batch_size: 640
  n_epochs: 20
  learning_rate: 1.4088291455249061e-05
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.1
  ent_coef: 3.2684571368341484e-06
  vf_coef: 0.5
  max_grad_norm: 2.0
policy:
  net_arch:
    pi:
    - 256
    - 256
    vf:
    - 256
    - 256
  activation_fn: tanh
  log_std_init: -0.8785801629695669
  ortho_init: true
normalize:
  norm_obs: true
  norm_reward: false
  clip_obs: 10.0
residual:
  scale: 0.3
  log_std_init: -1.0
  zero_init: true
  gate_parked: false
  gate_clearance_m: 0.0
bc:
  episodes_per_copy: 1
  batch_size: 512
  learning_rate: 0.001
  value_weight: 0.5
  log_std_init: -1.5
eval:
  freq_timesteps: 200000
  episodes: 10
  seed: 1000
  budget_from: null
