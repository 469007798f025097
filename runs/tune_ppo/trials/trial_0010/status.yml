state: training
run_id: b3f27b9f599843508cdd3b2f12004613
timesteps: 296960
files:
  best_model.zip: 681df7b8d8497580e116b322b620c259ed23b7c0eb8daddd49200aa28c899b01
  best_vecnormalize.pkl: 8ce84c0e92dd016d3e96085a4adc082f3be9accab531c2fae0bda5d41cc4fce1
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
pid: 22363
host: vm
records:
  config.yml: 3b5512093b9ca485e6eb53b9d83d221ecd207a3fef46cd9a21309e4cf40139ed
  args.yml: 44e49279a5436b4bfd139f7c8822392f4292c86d2b042a6d794aac57169d6269
  hyperparams.yml: 985e4fd783b1f91a773c7880a7c5502122bc9221fa1dbaa80bb7d779458752e6
checkpoint:
  path: checkpoints/000000296960
  timesteps: 296960
  sha256: 408e87d9d4020d7732b32c0dd4923e1d521f050a6520ffb6e651c06e5f58720d
