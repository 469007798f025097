state: training
run_id: 15a0161bcebe4b8399fd6ef36cb2f7c5
timesteps: 0
files:
  best_policy.pt: b62ed53eb35b9c55f54958b68e4a8dc5ca8536b131d5c2b268c6c56b3e3be0fa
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
  args.yml: e182149d5be9e4d1fde12b7501ad2d35026e3b2711ee343745409beb247296d1
  hyperparams.yml: 4cd6ff3dd33fb06b6bc317b70019ba4be187ea3bb08b2740cff1243901656bf5
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: 6cde50c11a6d22b341e9f3e94a9255cb2d7eb8a8966271ba8ade38ce558e9e9b
