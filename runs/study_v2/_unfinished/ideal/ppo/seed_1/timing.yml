wall_time_s: 2180.017
learn_wall_s: 2178.121
eval_time_s: 16.258
bc_time_s: 0.0
env_time_s: 152.767
reference_time_s: 0.0
env_fraction: 0.0707
reference_fraction: 0.0
env_and_reference_fraction: 0.0707
env_fraction_of_learn_wall: 0.0701
agent_steps: 3952640
env_steps: 395264
agent_steps_per_s: 1814.7
env_steps_per_s: 181.5
env_steps_per_s_inside_env: 2587.4
env_steps_per_s_inside_env_and_reference: 2587.4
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
checkpoint_time_s: 1.4672
checkpoint_fraction: 0.00067
