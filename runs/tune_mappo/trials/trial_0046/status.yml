state: training
run_id: c6a077b632974c6e8fec02fba652b8ac
timesteps: 448000
files:
  best_policy.pt: 210581c2249f4db54bf56ec73efb58b0c47dd9efe584834e56a93df2995b52da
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
  args.yml: 943fed2381fd21aaa1d21b419baed5782164e59ba7e3d1c3b0f836a75b100e8b
  hyperparams.yml: 2a0fb59735855efcf9c70a682794b6ba17b25ba448602710730520c7841b3dc5
checkpoint:
  path: checkpoints/000000448000
  timesteps: 448000
  sha256: ce7a7b68e28bc253277b50a991ed5ddeabe469de7995a5faa2b5c434b6f9bd1a
