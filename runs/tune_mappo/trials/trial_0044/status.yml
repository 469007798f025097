state: training
run_id: d32705c83fc8428ebf64f4cc0e4a6159
timesteps: 256000
files:
  best_policy.pt: 4c2c6e97787ae18f9177ed4d696bafa75eee356d62daa82db4dd1f3f66c91f88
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
  args.yml: e915de60966670a827da48267a584b76116b2a63b3f5f788070594b955e68013
  hyperparams.yml: 23b62b138a37b5a74f28728f3cac20dcf4415cbfa32b130c441425e0f905e88a
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: 036da91ed7ad72846f3fcf6d945741dac0c0a9875d49e5935969989c4dcb1bf9
