wall_time_s: 525.012
learn_wall_s: 518.348
eval_time_s: 57.088
bc_time_s: 0.0
env_time_s: 137.465
reference_time_s: 102.467
env_fraction: 0.298
reference_fraction: 0.2221
env_and_reference_fraction: 0.5202
env_fraction_of_learn_wall: 0.2652
agent_steps: 1920000
env_steps: 192000
agent_steps_per_s: 3704.1
env_steps_per_s: 370.4
env_steps_per_s_inside_env: 1396.7
env_steps_per_s_inside_env_and_reference: 800.2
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
