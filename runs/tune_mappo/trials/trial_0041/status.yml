state: training
run_id: 2e15bbec951642169d631d62d0e90c4c
timesteps: 0
files:
  best_policy.pt: 13f6500192fc2f719ee72db3f90461581f9acf3a914ab12b3d1869547582739a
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
  args.yml: 0056efc441a3af79cff31f4336a80b2ffa8e783023b02cd5c9af696f735d5dd6
  hyperparams.yml: b34588f79f53672b890ebcdadc5c61886f287decc089f3b9188ddd101c387201
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: 4c9587ef4b2e9913d27da6725d00437a466f20d0f2f218f689072ea508614fb5
