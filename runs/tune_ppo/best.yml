search: training/searches/ppo.yml
search_sha256: 1609e1acc50dba703ced25494561b901c3a31ef8a338c7c571294c8a286f4a4f
method: ppo
backend: sb3
algo: ppo
scenario: four_nodes_10
evaluation:
  seed: 1000
  episodes: 10
trial_timesteps: 2000000
n_trials: 50
trials:
  complete: 9
  pruned: 41
  failed: 0
  interrupted: 4
n_pruned: 41
best_trial: 28
score: 0.2604689330062656
objective: training.selection.selection_score of the trial's best checkpoint on the
  evaluation seeds (smaller is better)
run_folder: trials/trial_0028
params:
  ppo.learning_rate: 3.085898130520769e-05
  ppo.n_steps: 128
  ppo.batch_size: 1280
  ppo.n_epochs: 20
  ppo.gae_lambda: 0.95
  ppo.clip_range: 0.1
  ppo.ent_coef: 0.0001215606743455632
  ppo.max_grad_norm: 0.3
  policy.log_std_init: -1.141062954629075
  policy.net_arch: medium
hyperparams:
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
hp_args: '--hp ppo.learning_rate=3.085898130520769e-05 --hp ppo.n_steps=128 --hp ppo.batch_size=1280
  --hp ppo.n_epochs=20 --hp ppo.gae_lambda=0.95 --hp ppo.clip_range=0.1 --hp ppo.ent_coef=0.0001215606743455632
  --hp ppo.max_grad_norm=0.3 --hp policy.log_std_init=-1.141062954629075 --hp ''policy.net_arch={pi:
  [256, 256], vf: [256, 256]}'''
train_args:
- --set
- reward_preset=v2
command: swarm-train --backend sb3 --algo ppo --scenario four_nodes_10 --set reward_preset=v2
  --tuned-from /work/main/runs/tune_ppo
