wall_time_s: 605.597
learn_wall_s: 603.107
eval_time_s: 124.529
bc_time_s: 0.0
env_time_s: 322.448
env_fraction: 0.6738
env_fraction_of_learn_wall: 0.5346
agent_steps: 3000320
env_steps: 300032
agent_steps_per_s: 4974.8
env_steps_per_s: 497.5
env_steps_per_s_inside_env: 930.5
n_copies: 4
n_robots: 10
workers: 0
torch_threads: 1
cpu_count: 2
definitions: env_fraction = env_time_s / (learn_wall_s - eval_time_s); env_steps =
  steps of one env copy
