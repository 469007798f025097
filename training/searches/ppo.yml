# Declared hyperparameter search of SB3 PPO on four_nodes_10 (issue 33 item 4), committed before
# any of its results.  Run: swarm-tune training/searches/ppo.yml --out runs/tune_ppo
# (training/tuning.py; docs/training.md "Tuning (swarm-tune)").
#
# Every trial is one swarm-train run of trial_timesteps robot-steps from train_seed, its
# checkpoints evaluated every eval.freq_timesteps on the tuning seeds 1000-1009 (never the
# selection range 2000-2999 or the test set); the trial's value is its best checkpoint's
# training.selection.selection_score (smaller is better), the pruner sees the best score so far
# at each evaluation (steps = robot-steps).  The space follows rl-zoo3's PPO sampler
# (hyperparams_opt.py sample_ppo_params), cut to the keys ppo.yml has; gamma stays 0.99 =
# reward.shaping_gamma, so that the shaping term stays potential-based.
method: ppo
backend: sb3
algo: ppo
scenario: four_nodes_10
train_args: [--set, reward_preset=v2]   # the reward study v2 trains on (issue 33 item 1)
train_seed: 0
trial_timesteps: 2000000    # robot-steps per trial (10 evaluations)
n_trials: 50
sampler:
  seed: 0                   # TPESampler(seed = 0 + finished trials)
  n_startup_trials: 10      # random trials before TPE models the results
pruner:
  name: median              # optuna.pruners.MedianPruner, as rl-zoo3's default
  n_startup_trials: 5       # no pruning before 5 trials finished
  n_warmup_steps: 400000    # nor before a trial's 2nd evaluation (robot-steps)
evaluation:
  seed: 1000                # tuning seeds 1000..1009
  episodes: 10
fixed:
  eval.freq_timesteps: 200000
space:
  ppo.learning_rate: {type: float, low: 1.0e-5, high: 1.0e-3, log: true}
  ppo.n_steps: {type: categorical, choices: [128, 256, 512]}   # rollouts of 5,120-20,480 samples (x 40 slots): every batch size divides them
  ppo.batch_size: {type: categorical, choices: [640, 1280, 2560, 5120]}
  ppo.n_epochs: {type: categorical, choices: [5, 10, 20]}
  ppo.gae_lambda: {type: categorical, choices: [0.9, 0.95, 0.98]}
  ppo.clip_range: {type: categorical, choices: [0.1, 0.2, 0.3]}
  ppo.ent_coef: {type: float, low: 1.0e-8, high: 1.0e-2, log: true}
  ppo.max_grad_norm: {type: categorical, choices: [0.3, 0.5, 1.0, 2.0]}
  policy.log_std_init: {type: float, low: -2.0, high: 0.0}
  policy.net_arch:
    type: categorical
    choices:
      small: {pi: [64, 64], vf: [64, 64]}
      medium: {pi: [256, 256], vf: [256, 256]}
