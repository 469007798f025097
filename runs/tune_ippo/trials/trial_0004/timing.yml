wall_time_s: 176.06
learn_wall_s: 175.911
eval_time_s: 54.537
bc_time_s: 0.0
env_time_s: 26.472
reference_time_s: 0.0
env_fraction: 0.2181
reference_fraction: 0.0
env_and_reference_fraction: 0.2181
env_fraction_of_learn_wall: 0.1505
agent_steps: 2048000
env_steps: 204800
agent_steps_per_s: 11642.2
env_steps_per_s: 1164.2
env_steps_per_s_inside_env: 7736.4
env_steps_per_s_inside_env_and_reference: 7736.4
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
checkpoint_time_s: 0.0178
backend: benchmarl
algo: ippo
iterations: 32
benchmarl_eval_time_s: 0.0
selection_eval_time_s: 54.537
selection_evaluations: 10
mean_return: .nan
learner_time_s: 73.915
learner_fraction: 0.609
env_steps_per_s_without_evaluations: 1687.3
