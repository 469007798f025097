state: training
run_id: 545f7bd2154a43df8e26ee1df0a2e2a8
timesteps: 0
files:
  best_policy.pt: 5225863c67f3104a793bb19727b6eae017174e63bf14a27b000503e505f4b6e2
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
  args.yml: 8a561202f797df14144321198f21592fcf59fd8fc44d7d52db7983694ee9f459
  hyperparams.yml: 84ea610956a7dadb4494e97b1920f1d0209ce46c52b63b29858675240959141c
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: e8fd3cf0317c4ad64c1bf37b458e4037197ee7023a1bbbe81523957f2b8d0a62
