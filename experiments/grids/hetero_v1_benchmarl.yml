# The hyperparameters of the heterogeneous learned study (experiments/grids/hetero_v1.yml), declared
# with it before any of its results: the packaged training/hyperparams/benchmarl.yml as it was when the
# study was declared, plus the stopping rule of learning v2 (docs/training.md, "Budgets to
# convergence"): a run stops once the last 20 % of its robot-steps improved its best selection-seed
# deviation by less than 5 %, but not before 20M robot-steps (from-scratch methods), else at the
# study's cap (training.robot_steps). Nothing below changes after a result is seen.
#
# BenchMARL hyperparameters for swarm-train --backend benchmarl, keyed by scenario.
#
# "default" applies to every scenario; a scenario's own key overrides it field by field.
# Sections are BenchMARL's config dataclasses, field by field: experiment (ExperimentConfig),
# model and critic_model (MlpConfig), algorithms.<algo> (MappoConfig, IppoConfig, ...: only the
# section of --algo is used); unset fields keep BenchMARL's defaults.  eval is swarm-train's own
# checkpoint selection (best_policy.pt, evaluations.yml), with the keys of hyperparams/ppo.yml.
# `swarm-train --backend benchmarl --hp experiment.lr=1e-4` overrides one value for one run.
#
# Units: BenchMARL counts frames = steps of one env copy (all N robots); --timesteps counts
# robot-steps as in every backend, so max_n_frames = timesteps / N.  A batch of
# on_policy_collected_frames_per_batch frames comes from n_copies copies stepped as one batch
# (n_copies x frames_per_batch / n_copies steps); on_policy_minibatch_size counts frames too (each
# holds N robots' samples), on_policy_n_minibatch_iters is the number of epochs.

default:
  n_copies: 32                   # env copies in one batched env (on_policy/off_policy_n_envs_per_worker)
  physics: exact                 # training env's engine (--physics): exact = one pymunk space per copy (the documented runs); shared = copies share pymunk spaces (faster at many copies, not bit-identical)
  sensing: exact                 # training envs' sensing path (--sensing; added 2026-12-25 with the packaged table's, before any run of this study): exact = each copy's own noise stream
  experiment:
    sampling_device: cpu
    train_device: cpu
    buffer_device: cpu
    share_policy_params: true    # one policy for all robots (parameter sharing), as SB3 and RLlib
    prefer_continuous_actions: true
    gamma: 0.99                  # = reward.shaping_gamma
    lr: 3.0e-4
    clip_grad_norm: true
    clip_grad_val: 0.5
    on_policy_collected_frames_per_batch: 6400   # 200 steps of the 32 copies
    on_policy_minibatch_size: 1600               # 16,000 robot-samples
    on_policy_n_minibatch_iters: 10              # epochs, as SB3's n_epochs
    off_policy_collected_frames_per_batch: 6400
    off_policy_n_optimizer_steps: 100
    off_policy_train_batch_size: 256
    off_policy_memory_size: 1000000
    exploration_eps_init: 0.8    # epsilon-greedy of qmix, vdn, iql (and maddpg/iddpg's noise scale): first value (BenchMARL's default)
    exploration_eps_end: 0.01    # ... after annealing (BenchMARL's default)
    exploration_anneal_frames: null   # frames over which it falls linearly (null: BenchMARL's default, a third of max_n_frames)
    evaluation: true
    evaluation_interval: 64000   # frames (a multiple of the batch); and at the first iteration
    evaluation_episodes: 4       # copies of the batched evaluation env, one episode each
    evaluation_static: true      # the same evaluation seeds every time
    evaluation_deterministic_actions: true
    render: false                # torchvision does not import beside the CPU torch: no videos
    create_json: false
    checkpoint_at_end: true
    keep_checkpoints_num: 1
    exclude_buffer_from_checkpoint: true   # the on-policy batch made the checkpoint 28 MB
  eval:                          # checkpoint selection, as the sb3 backend's (training/selection.py)
    freq_timesteps: 200000       # robot-steps between evaluations, rounded up to whole batches (and at the end)
    episodes: 3
    seed: 2000                   # eval seeds seed, seed+1, ...: the model-selection range 2000-2999 (experiments/seeds.py), apart from the reported test set (10000+)
    budget_from: null            # controller whose safety counts and distance set the checkpoint budget (null: potential-field)
    stop_rule: {min_timesteps: 20000000, window_fraction: 0.2, min_improvement: 0.05}   # learning v2: at least 20M robot-steps, then stop on a plateau
  model:
    num_cells: [64, 64]
    activation: tanh
  critic_model:
    num_cells: [64, 64]
    activation: tanh
  algorithms:
    mappo:
      share_param_critic: true
      clip_epsilon: 0.2
      entropy_coef: 0.0
      critic_coef: 0.5
      loss_critic_type: l2
      lmbda: 0.95
      scale_mapping: biased_softplus_1.0
      use_tanh_normal: true
      minibatch_advantage: false
    ippo:
      share_param_critic: true
      clip_epsilon: 0.2
      entropy_coef: 0.0
      critic_coef: 0.5
      loss_critic_type: l2
      lmbda: 0.95
      scale_mapping: biased_softplus_1.0
      use_tanh_normal: true
      minibatch_advantage: false
    masac: {}
    isac: {}
    maddpg: {}
    iddpg: {}
    # The value-based family: discrete actions only (action_type=discrete is set for them; the
    # table is swarm_env.action_table, docs/actions.md).  Off-policy: the experiment's off_policy_*
    # keys and the exploration_* epsilon schedule apply.  BenchMARL's defaults, spelled out.
    qmix:
      mixing_embed_dim: 32       # width of the monotonic mixing network
      delay_value: true          # a target network
      loss_function: l2
    vdn:
      delay_value: true
      loss_function: l2
    iql:
      delay_value: true
      loss_function: l2
