state: training
run_id: db2447e5ac5446c1926a7ab0056833a7
timesteps: 384000
files:
  best_policy.pt: f3207b8f7adee471f61de7948bbb2b3a4b86e633c480f281b4bb90ad312c5902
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
  args.yml: 828c5468894dc904d968f9370001bc0e0676f38d169bc3f8b0ab872b151e5a30
  hyperparams.yml: 251704eef99f7ad8ea012a0e670c4d14cf7a9d13237107be8de95cf9ea5eca6a
checkpoint:
  path: checkpoints/000000384000
  timesteps: 384000
  sha256: f967d8fb89b54d6edcf634ab0ea14b82460eba28a7cca0de8fb6c24b57bb09f0
