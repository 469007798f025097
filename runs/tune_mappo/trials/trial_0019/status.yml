state: training
run_id: 74bd0ddd63b14b0fa067db5b85a5c2be
timesteps: 0
files:
  best_policy.pt: 35a6b791c0a3ae2cc8c2dcc22420894d49e59d321d204e030ef775b425f31105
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
  args.yml: 83e257b0dc4cbda9e8fb032093918090d37304e85363de989658f7c0c6fb230c
  hyperparams.yml: 425e5bc968336f85e989045b92d05c875f242548e351d6d9fd63bd348cc42694
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: 5ffbc463628aa1da8b1bd0873006de2d468dd73355ea208c7357d83c8eaf9a98
