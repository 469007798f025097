scenario: four_nodes_10
backend: benchmarl
algo: mappo
timesteps: 40960000
seed: 1
n_envs: 32
n_robots: 10
physics: exact
group_by: all
mix: []
out: /work/main/runs/study_v2/.work/ideal/mappo/seed_1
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
  eval.freq_timesteps: 1280000
  eval.episodes: 20
  eval.seed: 2000
  eval.stop_rule:
    min_improvement: 0.05
    min_timesteps: 20480000
    window_fraction: 0.2
hyperparams: /work/wt/study/training/hyperparams/benchmarl.yml
tuned_from: /work/main/runs/tune_mappo
workers: 0
torch_threads: 1
update_threads: 1
fast_tanh: false
fast_loop: false
no_progress: true
no_tb: false
verbose: 0
env_runners: null
ray_address: null
tuned_from_sha256: cf229864cd3c5ce3f1f7ba6cf8655c9b38b122178b6cb10d3693350e0da9292a
frames: 4096000
