wall_time_s: 1685.738
learn_wall_s: 1631.289
eval_time_s: 83.561
bc_time_s: 0.0
env_time_s: 94.393
reference_time_s: 0.0
env_fraction: 0.061
reference_fraction: 0.0
env_and_reference_fraction: 0.061
env_fraction_of_learn_wall: 0.0579
agent_steps: 6400000
env_steps: 640000
agent_steps_per_s: 3923.3
env_steps_per_s: 392.3
env_steps_per_s_inside_env: 6780.2
env_steps_per_s_inside_env_and_reference: 6780.2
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
checkpoints: 25
checkpoint_time_s: 0.2398
backend: benchmarl
algo: mappo
iterations: 99
benchmarl_eval_time_s: 29.408
selection_eval_time_s: 54.154
selection_evaluations: 5
mean_return: .nan
learner_time_s: 1357.737
learner_fraction: 0.8772
env_steps_per_s_without_evaluations: 413.5
