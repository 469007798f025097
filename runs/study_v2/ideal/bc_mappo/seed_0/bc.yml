reference: potential-field
samples: 192000
steps: 5000
action_mse_first: 0.1586941033601761
action_mse_last: 0.04201842471957207
action_mse_final_4096: 0.0355994775891304
scale_mean_final: 0.21986229717731476
collect_s: 6.446
bc_time_s: 53.548
settings:
  episodes_per_copy: 1
  batch_size: 512
  learning_rate: 0.001
  scale_init: 0.22
