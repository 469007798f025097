wall_time_s: 898.483
learn_wall_s: 892.719
eval_time_s: 403.431
bc_time_s: 0.0
env_time_s: 177.19
reference_time_s: 147.975
env_fraction: 0.3621
reference_fraction: 0.3024
env_and_reference_fraction: 0.6646
env_fraction_of_learn_wall: 0.1985
agent_steps: 1004800
env_steps: 80384
agent_steps_per_s: 1125.6
env_steps_per_s: 90.0
env_steps_per_s_inside_env: 453.7
env_steps_per_s_inside_env_and_reference: 247.2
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
