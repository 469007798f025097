wall_time_s: 814.299
learn_wall_s: 811.131
eval_time_s: 91.459
bc_time_s: 0.0
env_time_s: 347.783
reference_time_s: 0.0
env_fraction: 0.4833
reference_fraction: 0.0
env_and_reference_fraction: 0.4833
env_fraction_of_learn_wall: 0.4288
agent_steps: 2001920
env_steps: 200192
agent_steps_per_s: 2468.1
env_steps_per_s: 246.8
env_steps_per_s_inside_env: 575.6
env_steps_per_s_inside_env_and_reference: 575.6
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
checkpoints: 13
checkpoint_time_s: 1.1927
checkpoint_fraction: 0.00147
