state: complete
run_id: 379fcf45834d4aa3b39276ecf7b20603
timesteps: 6400000
files:
  bc_policy.pt: 09d02aef4d9e4228295b211ddcaaadc3d0c3e18a9d5bcea85fb033a5bffa86a1
  best_policy.pt: f7e7dfaa1197a961cf176694df8a874854fd0a131df97018f3fdf997b3b4891f
  policy.pt: 5dd40b656994b9c68a2aded1e7c7faef410173887ef0131d7ea135955a9eb9c5
resumes: []
software:
  python: 3.11.7
  machine: x86_64
  swarm-env: 0.2.0
  numpy: 2.4.6
  scipy: 1.17.1
  pymunk: 7.4.0
  gymnasium: 1.2.2
  pettingzoo: 1.28.0
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
pid: 9919
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 06fc9449b702826b1d4683a2323c3e9c2cd5e05bfcbdfeb3063877797af09280
  hyperparams.yml: 1a9f152c533c3a729734d7293e9d0817bcec7ef7bba642d9c0186d8592de408a
stop:
  reason: stop_rule
  at_timesteps: 6400000
  window_from_timesteps: 5120000.0
  best_deviation_m_at_window_start: 0.08826147244115821
  best_deviation_m: 0.08826147244115821
  improvement: 0.0
  rule:
    min_timesteps: 5120000
    window_fraction: 0.2
    min_improvement: 0.05
