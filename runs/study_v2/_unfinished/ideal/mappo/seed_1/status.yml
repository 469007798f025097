state: interrupted
run_id: ed92a7a621794fe8b0e593b364400191
timesteps: 3712000
files:
  best_policy.pt: dca818f8644c08b7361fae178f0be144460e887565fcf0b8051c032d52cdfd66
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
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 65075ec500b2b5909df1ac53c3a19b158cf174ce871a662fd81c02c29b5749af
  hyperparams.yml: 8811ecd39dd750e52ce5d56a82c44571eb3c0f97409cbad239213265920dc77a
checkpoint:
  path: checkpoints/000003712000
  timesteps: 3712000
  sha256: 1bd7a5b28b72de0a9f82f270f9ccb5081f060ef7fc958174e4d7f1ec9e209baf
