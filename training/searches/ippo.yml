# Declared hyperparameter search of BenchMARL IPPO on four_nodes_10 (issue 33 item 4), committed
# before any of its results; the same protocol as ppo.yml (read it first).  Run:
# swarm-tune training/searches/ippo.yml --out runs/tune_ippo
#
# The space is ppo.yml's, in BenchMARL's keys (hyperparams/benchmarl.yml): frames per batch stay
# 6,400 (200 steps of 32 copies), which every minibatch size here divides; gamma stays 0.99 =
# reward.shaping_gamma, so that the shaping term stays potential-based.
method: ippo
backend: benchmarl
algo: ippo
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
  experiment.lr: {type: float, low: 1.0e-5, high: 1.0e-3, log: true}
  experiment.on_policy_minibatch_size: {type: categorical, choices: [400, 800, 1600, 3200]}   # frames (x 10 robots)
  experiment.on_policy_n_minibatch_iters: {type: categorical, choices: [5, 10, 20]}           # epochs
  experiment.clip_grad_val: {type: categorical, choices: [0.3, 0.5, 1.0, 2.0]}
  algorithm.lmbda: {type: categorical, choices: [0.9, 0.95, 0.98]}
  algorithm.clip_epsilon: {type: categorical, choices: [0.1, 0.2, 0.3]}
  algorithm.entropy_coef: {type: float, low: 1.0e-8, high: 1.0e-2, log: true}
  model.num_cells: {type: categorical, choices: {small: [64, 64], medium: [256, 256]}}
  critic_model.num_cells: {type: categorical, choices: {small: [64, 64], medium: [256, 256]}}
