# PPO hyperparameters for swarm-train, keyed by scenario.
#
# "default" applies to every scenario; a scenario's own key overrides it field by field
# (nested mappings are merged).  Plain data only: activation functions are names looked up in
# training.hyperparameters.activations, learning rate and clip range are constants (no schedules, no eval).
# `swarm-train --hp ppo.n_steps=64` overrides one value for one run.
#
# Units: n_steps is per SB3 slot (one slot = one robot of one env copy), so one rollout holds
# n_steps * n_copies * n_robots samples; total timesteps count samples (robot-steps), not env steps.

default:
  n_copies: 4                # env copies (--n-envs)
  physics: exact             # training envs' engine (--physics): exact = one pymunk space per copy (the documented runs); shared = copies share pymunk spaces (faster at many copies, not bit-identical)
  sensing: exact             # training envs' sensing path (--sensing): exact = each copy's own noise stream, float64 angles (the documented runs); fast = one noise stream per vector env, float32 angles (cheaper, not bit-identical)
  reference: potential-field # controller for --residual and --bc-steps (baselines.REGISTRY name)
  ppo:
    n_steps: 128
    batch_size: 1280
    n_epochs: 10
    learning_rate: 3.0e-4
    gamma: 0.99              # = reward.shaping_gamma, so the shaping term stays potential-based
    gae_lambda: 0.95
    clip_range: 0.2
    ent_coef: 0.0
    vf_coef: 0.5
    max_grad_norm: 0.5
  policy:
    net_arch: {pi: [64, 64], vf: [64, 64]}
    activation_fn: tanh
    log_std_init: -0.5
    ortho_init: true
  normalize:                 # VecNormalize; null disables it
    norm_obs: true
    norm_reward: false
    clip_obs: 10.0
  residual:
    scale: 0.3               # |correction| <= scale in action units
    log_std_init: -1.0
    zero_init: true          # output layer starts at 0: the run starts as the reference controller
    gate_parked: false       # true: no correction for robots the reference has parked at their slots
    gate_clearance_m: 0.0    # m; with gate_parked, a parked robot with a sensed neighbour nearer than this keeps its correction
  bc:
    episodes_per_copy: 1     # expert data: episodes x n_copies x max_cycles x n_robots samples
    batch_size: 512
    learning_rate: 1.0e-3
    value_weight: 0.5        # also fit the critic to the expert's discounted returns
    log_std_init: -1.5       # small exploration noise around the cloned mean
  eval:
    freq_timesteps: 200000   # team evaluation every this many timesteps (and at the end)
    episodes: 3
    seed: 2000               # eval seeds seed, seed+1, ...: the model-selection range 2000-2999 (experiments/seeds.py), apart from the reported test set (10000+)
    budget_from: null        # controller whose safety counts and distance set the checkpoint budget (null: the reference)

one_node_4:
  ppo:
    batch_size: 512

four_nodes_10: {}

dense_20:
  ppo:
    batch_size: 2560
