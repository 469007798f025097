wall_time_s: 1013.331
learn_wall_s: 1002.463
eval_time_s: 55.346
bc_time_s: 0.0
env_time_s: 141.372
reference_time_s: 0.0
env_fraction: 0.1493
reference_fraction: 0.0
env_and_reference_fraction: 0.1493
env_fraction_of_learn_wall: 0.141
agent_steps: 2001920
env_steps: 200192
agent_steps_per_s: 1997.0
env_steps_per_s: 199.7
env_steps_per_s_inside_env: 1416.1
env_steps_per_s_inside_env_and_reference: 1416.1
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
checkpoints: 17
checkpoint_time_s: 0.9368
checkpoint_fraction: 0.00093
