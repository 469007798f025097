state: training
run_id: 5a78cecdaa53439faa848db3ea1c4c5d
timesteps: 384000
files:
  best_policy.pt: 16a9f0f79ae8a4f7132db674caf1eee6f985a074d9e989c98a15c8dc6af41134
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
  args.yml: 549661c23e4cdbfe694310b57b0168991853cae95dac56d51b64027cb2c38b82
  hyperparams.yml: 3133d6214d300383b04949a5a392c90b1d260748dda9ce300f3905d827d8b9ad
checkpoint:
  path: checkpoints/000000384000
  timesteps: 384000
  sha256: c431d210592dd606f2b6187fde6c2393077ef3a8e1833d790cc08f3873dc39f4
