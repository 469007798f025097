state: training
run_id: b593356f58c4463f9305eebed086f276
timesteps: 0
files:
  best_policy.pt: 1c5a0d35678dd6de9968dcdfa0710b780ddbcafececca30c87c3aba5f07e97ee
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
  args.yml: 2745771bee7fea33a0c32900febc25bc468ad7e2e3a03367580a0846aaaf1df2
  hyperparams.yml: bbd9580f8eeee60c82ed0d198e327c288a9cd057df634090dae75277bf194df8
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: 06546af56faaa6fbb9c7ea13f341086e3dd1707b5492f661cac5c7ec1c426abf
