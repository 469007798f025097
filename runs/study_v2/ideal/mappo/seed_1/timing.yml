wall_time_s: 4250.55
learn_wall_s: 4249.487
eval_time_s: 226.946
bc_time_s: 0.0
env_time_s: 257.092
reference_time_s: 0.0
env_fraction: 0.0639
reference_fraction: 0.0
env_and_reference_fraction: 0.0639
env_fraction_of_learn_wall: 0.0605
agent_steps: 20480000
env_steps: 1062400
agent_steps_per_s: 4819.4
env_steps_per_s: 250.0
env_steps_per_s_inside_env: 4132.4
env_steps_per_s_inside_env_and_reference: 4132.4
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
checkpoints: 56
checkpoint_time_s: 1.0427
backend: benchmarl
algo: mappo
iterations: 319
benchmarl_eval_time_s: 71.317
selection_eval_time_s: 155.629
selection_evaluations: 16
mean_return: .nan
learner_time_s: 3513.214
learner_fraction: 0.8734
env_steps_per_s_without_evaluations: 264.1
