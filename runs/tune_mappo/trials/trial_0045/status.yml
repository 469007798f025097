state: training
run_id: 18579871745848308c00fb83b92487f5
timesteps: 384000
files:
  best_policy.pt: ccfa4a952a02abfe44db0a2a8e2822fb7fba9437531a3359b3e2163dcca5fefd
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
  args.yml: c3ef62dfae1db5d4105f9ce46be7c84d2db1b5672be3c7d6549c13dd13594285
  hyperparams.yml: 6bdb195f035bcba2f34c9fe8db76fa93df019d999874ea792f08cfe42b86539a
checkpoint:
  path: checkpoints/000000384000
  timesteps: 384000
  sha256: 3dee35239bd68be20b8f4e14af02798334fec5ce7501bd014d4d4d0912d1024e
