state: complete
run_id: f79ae19d41304fac9c237684393cfe66
timesteps: 2007040
files:
  best_model.zip: 6f5954e8a30b1c2e077a488b92259360b30db418f0c17beeeaa2af317b48e10c
  best_vecnormalize.pkl: c4a4da2ec9ca0d030e9a20322f428396da4e7fc03138927427dde26635c06edf
  model.zip: 248c0592d048579c62433cd8066ee6bad921d4d9e9bfe9144eb98ccbd904dd12
  vecnormalize.pkl: e78cc215ec96ff7537157bcf79c66a2041621e99b9e0e52599aef0cd4e470a8a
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
pid: 15515
host: vm
records:
  config.yml: 3b5512093b9ca485e6eb53b9d83d221ecd207a3fef46cd9a21309e4cf40139ed
  args.yml: cee8a4d8b04d30ef1e7c93c333795731e8947ab3b09cb5183969dbfb001f5ff3
  hyperparams.yml: 32bc4ef09d69b7a75e1e0ea43987f99d78464b70946f89188db26ee2fa7af908
