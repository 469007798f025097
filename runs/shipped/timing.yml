wall_time_s: 517.258
learn_wall_s: 514.533
eval_time_s: 130.132
bc_time_s: 0.0
env_time_s: 217.801
env_fraction: 0.5666
env_fraction_of_learn_wall: 0.4233
agent_steps: 3000320
env_steps: 300032
agent_steps_per_s: 5831.2
env_steps_per_s: 583.1
env_steps_per_s_inside_env: 1377.6
n_copies: 4
n_robots: 10
workers: 0
torch_threads: 1
cpu_count: 2
definitions: env_fraction = env_time_s / (learn_wall_s - eval_time_s); env_steps =
  steps of one env copy
