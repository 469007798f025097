state: training
run_id: c014e5c25de64035a390b823b2e8e9e9
timesteps: 1971200
files:
  best_model.zip: 309f5df5df21c96f84f272a16ea9c84491f85c9a6e77476db9ac59606665212d
  best_vecnormalize.pkl: 59b3237f2226ecb1115ca2f121b468e7c322590ab36d5ff389c5d6ca6cc0bcb7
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
pid: 22363
host: vm
records:
  config.yml: 3b5512093b9ca485e6eb53b9d83d221ecd207a3fef46cd9a21309e4cf40139ed
  args.yml: ad5f90c60d6754929d49bc8276869b188f7d195845d6c78548488d1f0bcfe579
  hyperparams.yml: b4aa9f3ad558b2d1eb704fbf9fd56b901574592b0b4f3375032c02e5a738016f
checkpoint:
  path: checkpoints/000001971200
  timesteps: 1971200
  sha256: cf3d70dbe49310fb68c52d173f81eddeea566379bd3cf9245525f899cc81b226
