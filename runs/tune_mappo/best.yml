search: training/searches/mappo.yml
search_sha256: 337ffc12d7178d58887653c622897e467cf585bbe92b009de5640f22dc991fa3
method: mappo
backend: benchmarl
algo: mappo
scenario: four_nodes_10
evaluation:
  seed: 1000
  episodes: 10
trial_timesteps: 2000000
n_trials: 50
trials:
  complete: 6
  pruned: 44
  failed: 0
  interrupted: 3
n_pruned: 44
best_trial: 13
score: 0.3281170382245343
objective: training.selection.selection_score of the trial's best checkpoint on the
  evaluation seeds (smaller is better)
run_folder: trials/trial_0013
params:
  experiment.lr: 2.9853100339466198e-05
  experiment.on_policy_minibatch_size: 400
  experiment.on_policy_n_minibatch_iters: 20
  experiment.clip_grad_val: 2.0
  algorithm.lmbda: 0.95
  algorithm.clip_epsilon: 0.1
  algorithm.entropy_coef: 1.217984871645417e-08
  model.num_cells: medium
  critic_model.num_cells: small
hyperparams:
  experiment.lr: 2.9853100339466198e-05
  experiment.on_policy_minibatch_size: 400
  experiment.on_policy_n_minibatch_iters: 20
  experiment.clip_grad_val: 2.0
  algorithm.lmbda: 0.95
  algorithm.clip_epsilon: 0.1
  algorithm.entropy_coef: 1.217984871645417e-08
  model.num_cells:
  - 256
  - 256
  critic_model.num_cells:
  - 64
  - 64
hp_args: --hp experiment.lr=2.9853100339466198e-05 --hp experiment.on_policy_minibatch_size=400
  --hp experiment.on_policy_n_minibatch_iters=20 --hp experiment.clip_grad_val=2.0
  --hp algorithm.lmbda=0.95 --hp algorithm.clip_epsilon=0.1 --hp algorithm.entropy_coef=1.217984871645417e-08
  --hp 'model.num_cells=[256, 256]' --hp 'critic_model.num_cells=[64, 64]'
train_args:
- --set
- reward_preset=v2
command: swarm-train --backend benchmarl --algo mappo --scenario four_nodes_10 --set
  reward_preset=v2 --tuned-from /work/main/runs/tune_mappo
