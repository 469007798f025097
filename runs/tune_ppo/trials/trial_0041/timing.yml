wall_time_s: 210.807
learn_wall_s: 210.602
eval_time_s: 5.673
bc_time_s: 0.0
env_time_s: 17.003
reference_time_s: 0.0
env_fraction: 0.083
reference_fraction: 0.0
env_and_reference_fraction: 0.083
env_fraction_of_learn_wall: 0.0807
agent_steps: 168960
env_steps: 16896
agent_steps_per_s: 802.3
env_steps_per_s: 80.2
env_steps_per_s_inside_env: 993.7
env_steps_per_s_inside_env_and_reference: 993.7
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
checkpoint_time_s: 0.219
checkpoint_fraction: 0.00104
