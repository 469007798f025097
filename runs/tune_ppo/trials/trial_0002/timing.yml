wall_time_s: 2287.572
learn_wall_s: 2287.32
eval_time_s: 105.214
bc_time_s: 0.0
env_time_s: 404.031
reference_time_s: 0.0
env_fraction: 0.1852
reference_fraction: 0.0
env_and_reference_fraction: 0.1852
env_fraction_of_learn_wall: 0.1766
agent_steps: 2001920
env_steps: 200192
agent_steps_per_s: 875.2
env_steps_per_s: 87.5
env_steps_per_s_inside_env: 495.5
env_steps_per_s_inside_env_and_reference: 495.5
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
checkpoints: 36
checkpoint_time_s: 5.8423
checkpoint_fraction: 0.00255
