wall_time_s: 294.422
learn_wall_s: 294.372
eval_time_s: 20.38
bc_time_s: 0.0
env_time_s: 73.095
reference_time_s: 0.0
env_fraction: 0.2668
reference_fraction: 0.0
env_and_reference_fraction: 0.2668
env_fraction_of_learn_wall: 0.2483
agent_steps: 2007040
env_steps: 200704
agent_steps_per_s: 6818.0
env_steps_per_s: 681.8
env_steps_per_s_inside_env: 2745.8
env_steps_per_s_inside_env_and_reference: 2745.8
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
checkpoints: 5
checkpoint_time_s: 0.1079
checkpoint_fraction: 0.00037
