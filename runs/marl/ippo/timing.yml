wall_time_s: 677.571
learn_wall_s: 676.5
eval_time_s: 49.586
bc_time_s: 0.0
env_time_s: 197.8
reference_time_s: 0.0
env_fraction: 0.3155
reference_fraction: 0.0
env_and_reference_fraction: 0.3155
env_fraction_of_learn_wall: 0.2924
agent_steps: 3008000
env_steps: 300800
agent_steps_per_s: 4446.4
env_steps_per_s: 444.6
env_steps_per_s_inside_env: 1520.7
env_steps_per_s_inside_env_and_reference: 1520.7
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
  and learner_time_s is the collector''s policy calls and TensorDict bookkeeping'
backend: benchmarl
algo: ippo
iterations: 47
mean_return: .nan
learner_time_s: 319.204
learner_fraction: 0.5092
env_steps_per_s_without_evaluations: 479.8
