wall_time_s: 5565.733
learn_wall_s: 5565.025
eval_time_s: 340.938
bc_time_s: 0.0
env_time_s: 361.52
reference_time_s: 0.0
env_fraction: 0.0692
reference_fraction: 0.0
env_and_reference_fraction: 0.0692
env_fraction_of_learn_wall: 0.065
agent_steps: 20480000
env_steps: 1337600
agent_steps_per_s: 3680.1
env_steps_per_s: 240.4
env_steps_per_s_inside_env: 3699.9
env_steps_per_s_inside_env_and_reference: 3699.9
n_copies: 32
robots_per_copy:
- 10
workers: 0
torch_threads: 1
cpu_count: 2
definitions: 'env_fraction = env_time_s / (learn_wall_s - eval_time_s); env_time_s
  excludes reference_time_s, the reference controller''s calls (residual mode); env_steps
  = steps of one env copy; benchmarl: learner_time_s = time in the algorithm''s process_batch
  (GAE, value targets) and the gradient steps; the rest of the loop beside env_time_s
  and learner_time_s is the collector''s policy calls and TensorDict bookkeeping;
  eval_time_s = benchmarl_eval_time_s (BenchMARL''s own evaluations) + selection_eval_time_s
  (the checkpoint selection: budget, evaluations, saving best_policy.pt)'
update_threads: 1
checkpoints: 74
checkpoint_time_s: 1.2718
backend: benchmarl
algo: mappo
iterations: 319
benchmarl_eval_time_s: 112.784
selection_eval_time_s: 228.154
selection_evaluations: 16
mean_return: .nan
learner_time_s: 4515.495
learner_fraction: 0.8644
env_steps_per_s_without_evaluations: 256.0
