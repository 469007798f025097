state: training
run_id: 151ff4263d324668a4a7e8afae707621
timesteps: 0
files:
  best_policy.pt: 9a8f4340d21e528681d707ea7b2d64b2dc682cd5f04a8dd7e6ce0f6e62d58e14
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
  args.yml: 7326d5a33efc4e02101bedd03dca484d6c302b7177ba2a2f791a44b0d2bd3676
  hyperparams.yml: 40aa140d73f78a24635c994dd8cf1c5dba83c5ccbe3ca1362a4dbd02449377a9
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: 750c71301a3bf2b3e13682dd6500c3bd81520f439526da74a3250a7a47bfa099
