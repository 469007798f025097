wall_time_s: 3956.705
learn_wall_s: 3954.974
eval_time_s: 20.942
bc_time_s: 0.0
env_time_s: 271.374
reference_time_s: 0.0
env_fraction: 0.069
reference_fraction: 0.0
env_and_reference_fraction: 0.069
env_fraction_of_learn_wall: 0.0686
agent_steps: 6277120
env_steps: 627712
agent_steps_per_s: 1587.1
env_steps_per_s: 158.7
env_steps_per_s_inside_env: 2313.1
env_steps_per_s_inside_env_and_reference: 2313.1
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
checkpoints: 64
checkpoint_time_s: 2.7736
checkpoint_fraction: 0.0007
