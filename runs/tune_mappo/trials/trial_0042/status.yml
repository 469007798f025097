state: training
run_id: 7519a693e7ad46cbbbccb37b5cb41e3d
timesteps: 256000
files:
  best_policy.pt: 098e89472a5a38c9a28c7d04c8285d2a4cbe85d36ed0a4c091475396435a24bf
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
pid: 22362
host: vm
records:
  config.yml: 3b5512093b9ca485e6eb53b9d83d221ecd207a3fef46cd9a21309e4cf40139ed
  args.yml: 86c6febfb1c45dd4403acb9db4d14350700393ef4226eba221ba7d44347b6b2f
  hyperparams.yml: af15ac440962384262c0b5cb8b855be80f84694ecebdf20a5f6761d4f8df5b05
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: 126cb635e510ec35e7708b92570ca869d59e71be037a314d7df3253c4ec84493
