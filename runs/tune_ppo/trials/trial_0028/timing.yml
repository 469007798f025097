wall_time_s: 2264.621
learn_wall_s: 2263.387
eval_time_s: 47.877
bc_time_s: 0.0
env_time_s: 145.064
reference_time_s: 0.0
env_fraction: 0.0655
reference_fraction: 0.0
env_and_reference_fraction: 0.0655
env_fraction_of_learn_wall: 0.0641
agent_steps: 2001920
env_steps: 200192
agent_steps_per_s: 884.5
env_steps_per_s: 88.4
env_steps_per_s_inside_env: 1380.0
env_steps_per_s_inside_env_and_reference: 1380.0
n_copies: 4
robots_per_copy:
- 10
- 10
- 10
- 10
workers: 0
torch_threads: 1
cpu_count: 2
definitions: env_fraction = env_time_s / (learn_wall_s - eval_time_s); env_time_s
  excludes reference_time_s, the reference controller's calls (residual mode); env_steps
  = steps of one env copy
update_threads: 1
checkpoints: 28
checkpoint_time_s: 1.4535
checkpoint_fraction: 0.00064
