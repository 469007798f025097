state: training
run_id: c40d420a2fef4150a26709c631d25dbb
timesteps: 384000
files:
  best_policy.pt: bbb71e6b43171296d0a97447d7888e6ed4646552c62d25d586253cf4c171cba1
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
  args.yml: 8bf99869164308e94ff6106eca022a6aa483ac1cd02e21783bb19cd9c3d0486b
  hyperparams.yml: 067c089a4e70bc61b05b420648cadd7554b8b75612098af4af32fe1d30cf50c4
checkpoint:
  path: checkpoints/000000384000
  timesteps: 384000
  sha256: cef51a8db2dfc3c581ea62d93d14e03b9c0c301ea602e8e787288ab9fad9de95
