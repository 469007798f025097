state: training
run_id: c2d12975519d432f816554ebf0ed31da
timesteps: 256000
files:
  best_policy.pt: a7e9d286bb4676c873f83dab9332f5656b9e5b36a6fe09bf5b0caa3b0394105c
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
  args.yml: 0e3d80cce279a343984388940915d18c1f7eee92bac2b28e85916e31a11abfcb
  hyperparams.yml: 2275fc6f9a963cef1c22ce166c01c29ab66887e7290a0bc615eb8278aa58fcb2
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: 9910522e264fe126e136a11433ddde1974be1a04c725f5f64dd66285c7f56112
