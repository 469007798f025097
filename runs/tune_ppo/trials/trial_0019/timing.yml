wall_time_s: 2630.114
learn_wall_s: 2630.032
eval_time_s: 81.987
bc_time_s: 0.0
env_time_s: 224.775
reference_time_s: 0.0
env_fraction: 0.0882
reference_fraction: 0.0
env_and_reference_fraction: 0.0882
env_fraction_of_learn_wall: 0.0855
agent_steps: 2001920
env_steps: 200192
agent_steps_per_s: 761.2
env_steps_per_s: 76.1
env_steps_per_s_inside_env: 890.6
env_steps_per_s_inside_env_and_reference: 890.6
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
checkpoints: 41
checkpoint_time_s: 5.7008
checkpoint_fraction: 0.00217
