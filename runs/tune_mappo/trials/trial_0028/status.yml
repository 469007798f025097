state: training
run_id: f27d0142fae041409ad1f68831f05d07
timesteps: 384000
files:
  best_policy.pt: 962692c017bcb5f94570a45c752c8652d743b8218a4dc38d4181262cc2d7acfb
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
  args.yml: 4001603f0472f13a6223827918ac8d8cad24fa7bd3fc238c10b795c7ac3158c9
  hyperparams.yml: 19e3cf214cbb87eca77b69b24d6dc44d70ec7fc7ad24846f5b402efe28c81c03
checkpoint:
  path: checkpoints/000000384000
  timesteps: 384000
  sha256: 4cfed25184427aa03aab9fcaa76f3263b27b3eeb671da41e7aa0a9b71adf9cb1
