state: training
run_id: f468fe06ed714d13bf996d77ccb6370e
timesteps: 256000
files:
  best_policy.pt: a3a206cc6b7ea4d20fe50e3ba1cffeebaf929ce6378a708e23fb698fe71106dc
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
pid: 15513
host: vm
records:
  config.yml: 3b5512093b9ca485e6eb53b9d83d221ecd207a3fef46cd9a21309e4cf40139ed
  args.yml: ec5410de49e37a58625bc0b0ec012b3a816207884a3d26406ea9efbeff895c79
  hyperparams.yml: 60602146e9427f978af12204f86b5a9c3c5c508b0a14ed3a141c627fd5ce3c21
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: c1e88e5ba9245dce493670f16c30046b5804c06a4d63f89054c36ead0213e398
