state: training
run_id: 3e8b2cb75e794d988bf783afb91f4ddc
timesteps: 256000
files:
  best_policy.pt: 9a372a425340fdb3263f55411193e4ef69189d11e478d4ca091abcd1a18b648c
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
  args.yml: bd26721d6589e527efd3403c4e4ef0030bddba8a94b91ebd4cf140bd98496ee9
  hyperparams.yml: 5f4119ae88d0d81c7144709bd2208aebd723b6e7454f9e5a7897c9bc2e213220
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: 0700407f1c1616214900f6963d439c5ae59b7cc904d12fe7804160fefc730f2f
