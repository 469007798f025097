state: training
run_id: 2a2fca0305b54345826d4b7b7132d110
timesteps: 256000
files:
  best_policy.pt: 7bd8121ffe0581eacde6a4275142139f71d4f4509a4cfccfaf8584fd3e24a6d9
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
  args.yml: 8370618c17619111e5fa0ef3c4a8d189614adba7742906ca3738771932cbf756
  hyperparams.yml: f82b0107f39d681c9c259bd6f2fea68740b823dec764626739fcaefb55d8ef0b
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: acd102f8161142cc957cd09d219d00ff66fe6317077a1193c9df5583894ca7cb
