wall_time_s: 243.567
learn_wall_s: 240.674
eval_time_s: 103.823
bc_time_s: 0.0
env_time_s: 39.95
reference_time_s: 41.271
env_fraction: 0.2919
reference_fraction: 0.3016
env_and_reference_fraction: 0.5935
env_fraction_of_learn_wall: 0.166
agent_steps: 1004800
env_steps: 80384
agent_steps_per_s: 4174.9
env_steps_per_s: 334.0
env_steps_per_s_inside_env: 2012.1
env_steps_per_s_inside_env_and_reference: 989.7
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
