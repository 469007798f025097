state: training
run_id: e7d0c63d0c5a454ab569543e3fa5dd2d
timesteps: 0
files:
  best_policy.pt: d195ba0cae3a7279679bb9d0b13df52d91708573015177fc90e10d7bb12bffd1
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
  args.yml: 33517108330dff072fd897bf875792937314658fc71974de55bb672b16555b72
  hyperparams.yml: 045922dc46a727059a4d47c116ca0da71e136eded72b220b41fc1884a61f89de
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: d75d18cfbc461e2511d7495eea34650b6fe760fbb5b45356176d8e17a91b6f80
