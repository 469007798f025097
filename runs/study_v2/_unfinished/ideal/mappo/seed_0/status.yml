state: interrupted
run_id: fe36ae64cabb40af9793b9753aca084d
timesteps: 7104000
files:
  best_policy.pt: 291cf31967261123209852a4c74ce699c15926b62de50d942d5a9fc55fd6369d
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
  args.yml: 223834b90780c2c427db9652214284e9acc35c8f96f32423ad0ca9334873f756
  hyperparams.yml: 8811ecd39dd750e52ce5d56a82c44571eb3c0f97409cbad239213265920dc77a
checkpoint:
  path: checkpoints/000007104000
  timesteps: 7104000
  sha256: 2b605a3e73e15f2163c1e098e3222874b081d260e9ebfc5dd8319e6f01e7c2f4
