wall_time_s: 325.078
learn_wall_s: 322.891
eval_time_s: 31.509
bc_time_s: 0.0
env_time_s: 69.284
reference_time_s: 64.322
env_fraction: 0.2378
reference_fraction: 0.2207
env_and_reference_fraction: 0.4585
env_fraction_of_learn_wall: 0.2146
agent_steps: 3000320
env_steps: 300032
agent_steps_per_s: 9292.1
env_steps_per_s: 929.2
env_steps_per_s_inside_env: 4330.4
env_steps_per_s_inside_env_and_reference: 2245.6
n_copies: 4
n_robots: 10
workers: 0
torch_threads: 1
cpu_count: 2
definitions: env_fraction = env_time_s / (learn_wall_s - eval_time_s); env_time_s
  excludes reference_time_s, the reference controller's calls (residual mode); env_steps
  = steps of one env copy
