state: training
run_id: fa0c144161bc4950abd6f48fa6fd32c9
timesteps: 256000
files:
  best_policy.pt: 403f8bf9c51ba95e6e5997caaa9d8868673391b9b880097d29d347827ffe6fef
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
  args.yml: b28a30eb2c7154875578d9b82f24078940a2d3d584cf88bf3c672327684c63d4
  hyperparams.yml: 779fe891269d89c17d1e0d312ac57ea06f3e89e7d00135734c86b2c6a186a1f5
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: 9f24b922669314682cd7b6dca23cf86ddc6319b2576265ec2adc7992da522abc
