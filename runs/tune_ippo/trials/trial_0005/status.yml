state: training
run_id: 8742b08839674b5183c3c3155aeb7393
timesteps: 640000
files:
  best_policy.pt: d4f347283f0416adc929dc7084d4acaa83c39b8738efb498ed52f828e3c54ca8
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
pid: 24399
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 85695afa75f680adeac065b6e354125445c30070dd380f2f0a3d391f284c17be
  hyperparams.yml: 1c6e8703ddb1c4d36871177fe636f53c8eab68fcb2b08f0ef6635dc62cfaffe0
checkpoint:
  path: checkpoints/000000640000
  timesteps: 640000
  sha256: c43eac4eb07c45a1c265d195f314b15216beee7bd5f996f68e440efef28e50f1
