state: training
run_id: ae3bcc326d834f1cab03d16f7999874f
timesteps: 256000
files:
  best_policy.pt: f9dcbf7ff0c841a892db6d165be0f887dd89fe39d33e5cc5d45cdbe80c869c6a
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
  args.yml: 95cfa3a1b280624d3d880ab4326e3f973bf862f874dd513d460ab5b899be7daa
  hyperparams.yml: b220db247a8997ab4a29429e7ba80b00b8267859ef7bf3576dbd37eea417d17a
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: 153c31c615f84ae3dfc90b9630c6649e97ac3b53079c4fbeafd15e04790b4e77
