wall_time_s: 1014.206
learn_wall_s: 1010.989
eval_time_s: 123.606
bc_time_s: 0.0
env_time_s: 600.778
env_fraction: 0.677
env_fraction_of_learn_wall: 0.5942
agent_steps: 3000320
env_steps: 300032
agent_steps_per_s: 2967.7
env_steps_per_s: 296.8
env_steps_per_s_inside_env: 499.4
n_copies: 4
n_robots: 10
workers: 0
torch_threads: 1
cpu_count: 2
definitions: env_fraction = env_time_s / (learn_wall_s - eval_time_s); env_steps =
  steps of one env copy
