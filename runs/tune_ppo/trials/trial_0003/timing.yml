wall_time_s: 3147.516
learn_wall_s: 3147.305
eval_time_s: 80.921
bc_time_s: 0.0
env_time_s: 285.898
reference_time_s: 0.0
env_fraction: 0.0932
reference_fraction: 0.0
env_and_reference_fraction: 0.0932
env_fraction_of_learn_wall: 0.0908
agent_steps: 2007040
env_steps: 200704
agent_steps_per_s: 637.7
env_steps_per_s: 63.8
env_steps_per_s_inside_env: 702.0
env_steps_per_s_inside_env_and_reference: 702.0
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
checkpoints: 47
checkpoint_time_s: 6.214
checkpoint_fraction: 0.00197
