wall_time_s: 228.387
learn_wall_s: 228.312
eval_time_s: 20.677
bc_time_s: 0.0
env_time_s: 67.217
reference_time_s: 0.0
env_fraction: 0.3237
reference_fraction: 0.0
env_and_reference_fraction: 0.3237
env_fraction_of_learn_wall: 0.2944
agent_steps: 2007040
env_steps: 200704
agent_steps_per_s: 8790.8
env_steps_per_s: 879.1
env_steps_per_s_inside_env: 2985.9
env_steps_per_s_inside_env_and_reference: 2985.9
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
checkpoints: 4
checkpoint_time_s: 0.1043
checkpoint_fraction: 0.00046
