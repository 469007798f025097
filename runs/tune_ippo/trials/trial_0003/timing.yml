wall_time_s: 159.859
learn_wall_s: 159.691
eval_time_s: 65.678
bc_time_s: 0.0
env_time_s: 33.238
reference_time_s: 0.0
env_fraction: 0.3535
reference_fraction: 0.0
env_and_reference_fraction: 0.3535
env_fraction_of_learn_wall: 0.2081
agent_steps: 2048000
env_steps: 204800
agent_steps_per_s: 12824.7
env_steps_per_s: 1282.5
env_steps_per_s_inside_env: 6161.5
env_steps_per_s_inside_env_and_reference: 6161.5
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
checkpoints: 3
checkpoint_time_s: 0.0168
backend: benchmarl
algo: ippo
iterations: 32
benchmarl_eval_time_s: 0.0
selection_eval_time_s: 65.678
selection_evaluations: 10
mean_return: .nan
learner_time_s: 34.576
learner_fraction: 0.3678
env_steps_per_s_without_evaluations: 2178.4
