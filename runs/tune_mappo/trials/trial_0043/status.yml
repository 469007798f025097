state: training
run_id: ffe5c03cf6d74dcbbd44a71779ec6665
timesteps: 320000
files:
  best_policy.pt: acc36a98cef427c1d8ecb444bdd64f10f0b676ec1c85258d701c80b0dfe02146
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
  args.yml: b769f52000b45185c365c82c3845447d8917973e53dcbe9a52404dec2db36516
  hyperparams.yml: 1a53c64f63292c17cf93a6904c5187f7b0aaa38aaf36d00661d94dbb4cb8f188
checkpoint:
  path: checkpoints/000000320000
  timesteps: 320000
  sha256: e4ebaa0fee39af46ab8dcd2efbe5386ce5c04596ee4cccfcedb601de7fef9054
