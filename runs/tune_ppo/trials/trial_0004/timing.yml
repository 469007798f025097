wall_time_s: 622.159
learn_wall_s: 620.287
eval_time_s: 24.656
bc_time_s: 0.0
env_time_s: 88.524
reference_time_s: 0.0
env_fraction: 0.1486
reference_fraction: 0.0
env_and_reference_fraction: 0.1486
env_fraction_of_learn_wall: 0.1427
agent_steps: 2001920
env_steps: 200192
agent_steps_per_s: 3227.4
env_steps_per_s: 322.7
env_steps_per_s_inside_env: 2261.4
env_steps_per_s_inside_env_and_reference: 2261.4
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
checkpoints: 11
checkpoint_time_s: 0.7272
checkpoint_fraction: 0.00117
