wall_time_s: 757.9
learn_wall_s: 756.263
eval_time_s: 54.731
bc_time_s: 0.0
env_time_s: 263.522
reference_time_s: 0.0
env_fraction: 0.3756
reference_fraction: 0.0
env_and_reference_fraction: 0.3756
env_fraction_of_learn_wall: 0.3485
agent_steps: 3008000
env_steps: 300800
agent_steps_per_s: 3977.5
env_steps_per_s: 397.7
env_steps_per_s_inside_env: 1141.5
env_steps_per_s_inside_env_and_reference: 1141.5
n_copies: 32
robots_per_copy:
- 10
workers: 0
torch_threads: 1
cpu_count: 2
definitions: env_fraction = env_time_s / (learn_wall_s - eval_time_s); env_time_s
  excludes reference_time_s, the reference controller's calls (residual mode); env_steps
  = steps of one env copy
backend: benchmarl
algo: mappo
iterations: 47
mean_return: .nan
