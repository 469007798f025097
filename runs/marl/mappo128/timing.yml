wall_time_s: 821.394
learn_wall_s: 819.257
eval_time_s: 74.173
bc_time_s: 0.0
env_time_s: 322.197
reference_time_s: 0.0
env_fraction: 0.4324
reference_fraction: 0.0
env_and_reference_fraction: 0.4324
env_fraction_of_learn_wall: 0.3933
agent_steps: 3008000
env_steps: 300800
agent_steps_per_s: 3671.6
env_steps_per_s: 367.2
env_steps_per_s_inside_env: 933.6
env_steps_per_s_inside_env_and_reference: 933.6
n_copies: 128
robots_per_copy:
- 10
workers: 0
torch_threads: 1
cpu_count: 2
definitions: 'env_fraction = env_time_s / (learn_wall_s - eval_time_s); env_time_s
  excludes reference_time_s, the reference controller''s calls (residual mode); env_steps
  = steps of one env copy; benchmarl: learner_time_s = time in the algorithm''s process_batch
  (GAE, value targets) and the gradient steps; the rest of the loop beside env_time_s
  and learner_time_s is the collector''s policy calls and TensorDict bookkeeping'
backend: benchmarl
algo: mappo
iterations: 47
mean_return: .nan
learner_time_s: 361.871
learner_fraction: 0.4857
env_steps_per_s_without_evaluations: 403.7
