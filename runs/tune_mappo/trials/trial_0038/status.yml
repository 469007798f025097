state: training
run_id: 7f1039dc9208438da5f9973328e37a8a
timesteps: 640000
files:
  best_policy.pt: 9aa89927a2d495ada7e259e05dd9baffe391ce4d557bf777d92e493431413e07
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
  args.yml: fca0d30644edd5d2f6dbee5cd3ec797ec5c7927e8661c97c77ba6c320e5323f9
  hyperparams.yml: ad1f1af1d160db4033512d7d585a56b50a315ef1f1a39ef07117cc6757a5ca80
checkpoint:
  path: checkpoints/000000640000
  timesteps: 640000
  sha256: 7cedc069b822306a85a346e9ad15b9224388e5a24f96052e98d8b771d88f7dac
