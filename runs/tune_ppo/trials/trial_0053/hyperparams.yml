n_copies: 4
physics: exact
sensing: exact
reference: potential-field
ppo:
  n_steps: 256
  batch_size: 1280
  n_epochs: 10
  learning_rate: 0.0009503658917246465
  gamma: 0.99
  gae_lambda: 0.9
  clip_range: 0.2
  ent_coef: 6.396273578203187e-06
  vf_coef: 0.5
  max_grad_norm: 0.3
policy:
  net_arch:
    pi:
    - 64
    - 64
    vf:
    - 64
    - 64
  activation_fn: tanh
  log_std_init: -0.42184263424546253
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
