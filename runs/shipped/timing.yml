wall_time_s: 465.808
learn_wall_s: 462.751
eval_time_s: 140.191
bc_time_s: 0.0
env_time_s: 144.724
env_fraction: 0.4487
env_fraction_of_learn_wall: 0.3127
agent_steps: 3000320
env_steps: 300032
agent_steps_per_s: 6483.7
env_steps_per_s: 648.4
env_steps_per_s_inside_env: 2073.1
n_copies: 4
n_robots: 10
workers: 0
torch_threads: 1
cpu_count: 2
definitions: env_fraction = env_time_s / (learn_wall_s - eval_time_s); env_steps =
  steps of one env copy
