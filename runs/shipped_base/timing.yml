wall_time_s: 481.021
learn_wall_s: 478.614
eval_time_s: 104.913
bc_time_s: 0.0
env_time_s: 109.116
reference_time_s: 114.435
env_fraction: 0.292
reference_fraction: 0.3062
env_and_reference_fraction: 0.5982
env_fraction_of_learn_wall: 0.228
agent_steps: 3001600
env_steps: 240128
agent_steps_per_s: 6271.4
env_steps_per_s: 501.7
env_steps_per_s_inside_env: 2200.7
env_steps_per_s_inside_env_and_reference: 1074.2
n_copies: 4
robots_per_copy:
- 10
- 10
- 10
- 20
workers: 0
torch_threads: 1
cpu_count: 2
definitions: env_fraction = env_time_s / (learn_wall_s - eval_time_s); env_time_s
  excludes reference_time_s, the reference controller's calls (residual mode); env_steps
  = steps of one env copy
