wall_time_s: 2200.576
learn_wall_s: 2191.738
eval_time_s: 450.803
bc_time_s: 0.0
env_time_s: 629.735
reference_time_s: 535.467
env_fraction: 0.3617
reference_fraction: 0.3076
env_and_reference_fraction: 0.6693
env_fraction_of_learn_wall: 0.2873
agent_steps: 3001600
env_steps: 240128
agent_steps_per_s: 1369.5
env_steps_per_s: 109.6
env_steps_per_s_inside_env: 381.3
env_steps_per_s_inside_env_and_reference: 206.1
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
