state: training
run_id: f2267ae479844da8b8f85c9a19abbdb8
timesteps: 0
files:
  best_policy.pt: 81abdf5731897e79555a4936c3a6a4f442c47a98ff8eeaca3c03784c70a2428c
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
  args.yml: 3a5c10f92d13607a0fa10ac870b092648c57a3f4d1913f34538021f61d77294b
  hyperparams.yml: 2e96ba7464213a4f8b6c0d765eeb1847a43848ba69aa6f1c5c6d4c785992b22d
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: 253eb12df8f120c89237b266a4d8ecb2028cc50f7a70967521eeb5975c5e9905
