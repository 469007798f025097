state: training
run_id: 665ae9f459174b0bace6c5a1412a8971
timesteps: 768000
files:
  best_policy.pt: 2fcd218ba51b478f0aea10a5781c349ac2404088aae31792f10c6cce80416581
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
  args.yml: b2654ce6e8cdb02d9ab0c6b08a22be63e821ce70c9a8b5fb4159652560981b3e
  hyperparams.yml: be97a7a5e383c1988177a47c300ec404c1d64d86bf5b62fafb1c2cca7a1458f9
checkpoint:
  path: checkpoints/000000768000
  timesteps: 768000
  sha256: 8d481c8e965990be8328599285d237af252845d9486dc564da5f77a0d7d37557
