state: training
run_id: f2e15cddf30248938da5299163405dd5
timesteps: 0
files:
  best_policy.pt: 74cf8253d6f82c3a4a2fc87caf22274240c56f782b3611949cce8f99310150f3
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
  args.yml: 1a293bf070b4ab5f46b4e210f836bb053e535482fc00def91245babdec6e0111
  hyperparams.yml: 74222187b19d2236fa52276de7eda025c4f4613425fe985ce1c511fc1fbd13c1
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: 0777e512a9aa362b792c255155e0a8147fb0e2fe3f4c57ed4066e4bf851cff38
