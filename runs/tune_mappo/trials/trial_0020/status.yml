state: training
run_id: 93182875f0f54ac5a80346c60c46c551
timesteps: 256000
files:
  best_policy.pt: 29f5679a389f2d8095583bad41ea764fec8f0f1138d3e1bdf3dfe91ad21c083f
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
  args.yml: 11ca9b4c88bfca60a03a20317cb1c09226d794bb038a6dcb0ab7a84096aad2b5
  hyperparams.yml: 0fa34a1223f7b071b701680d764cb29860077ac198ba6a7a54a22b1e1a5d258d
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: 0c140f1122895ff7d746c31f5a4e312c509ff41b3d602129d7cde4e646cfc019
