n_copies: 32
physics: exact
experiment:
  sampling_device: cpu
  train_device: cpu
  buffer_device: cpu
  share_policy_params: true
  prefer_continuous_actions: true
  gamma: 0.99
  lr: 2.9853100339466198e-05
  clip_grad_norm: true
  clip_grad_val: 2.0
  on_policy_collected_frames_per_batch: 6400
  on_policy_minibatch_size: 400
  on_policy_n_minibatch_iters: 20
  off_policy_collected_frames_per_batch: 6400
  off_policy_n_optimizer_steps: 100
  off_policy_train_batch_size: 256
  off_policy_memory_size: 1000000
  exploration_eps_init: 0.8
  exploration_eps_end: 0.01
  exploration_anneal_frames: null
  evaluation: true
  evaluation_interval: 64000
  evaluation_episodes: 4
  evaluation_static: true
  evaluation_deterministic_actions: true
  render: false
  create_json: false
  checkpoint_at_end: true
  keep_checkpoints_num: 1
  exclude_buffer_from_checkpoint: true
eval:
  freq_timesteps: 1280000
  episodes: 20
  seed: 2000
  budget_from: null
  stop_rule:
    min_improvement: 0.05
    min_timesteps: 20480000
    window_fraction: 0.2
model:
  num_cells:
  - 256
  - 256
  activation: tanh
critic_model:
  num_cells:
  - 64
  - 64
  activation: tanh
algorithm:
  share_param_critic: true
  clip_epsilon: 0.1
  entropy_coef: 1.217984871645417e-08
  critic_coef: 0.5
  loss_critic_type: l2
  lmbda: 0.95
  scale_mapping: biased_softplus_1.0
  use_tanh_normal: true
  minibatch_advantage: false
