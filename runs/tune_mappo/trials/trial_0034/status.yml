state: training
run_id: 28b974ebb8174001aa8e11b82323a979
timesteps: 768000
files:
  best_policy.pt: 62b6ff7eeaa2692444031e237f034bcad7486588381b3f1681a0c925bce2da28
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
  args.yml: e016adbe8f16007fbfd3c4de0f75b71627d70420820bf1ef0fea8d790e4a3795
  hyperparams.yml: c4a638c36918e7c3bc652eaae3c435bd8897231cdf752bf3e96a56655f0eb83f
checkpoint:
  path: checkpoints/000000768000
  timesteps: 768000
  sha256: c53237fdd186e2512b3982d765cdb03daa09fd668c4278ed5fb04af133edb783
