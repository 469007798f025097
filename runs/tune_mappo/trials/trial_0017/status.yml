state: training
run_id: 6ebdb0cc863c41089793953b577a8774
timesteps: 0
files:
  best_policy.pt: d2eb8b31b3de12d155d335ad9917fc45a51b0604fe9fba044b99d0d5aeed1e12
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
  args.yml: 4947ceefed9225e05bc6e10d09240b39bb941efebd73a1f8fc9d3e8a497f8cc1
  hyperparams.yml: 777c7ddc6f625c652a5ef734e2e36e82ffbce4bc02dae48e652d86363a11ad8e
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: e78003be6d7b1a11e24afac7ebfbe2b37ee6ea98f3481ec19f6791e8c89fcef4
