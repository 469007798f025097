state: training
run_id: 60af2f426f4c489eb8d68da83a5a9f34
timesteps: 0
files:
  best_policy.pt: 4bdb314b5efe1d097894658cd9bbd75221506bc33cb8c43a9f60ac97bf8433ad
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
pid: 20963
host: vm
records:
  config.yml: c8272f0eac6d72fc1475dd3462cbdbb336eb4d40da0b4babae99ec5109e5a4eb
  args.yml: ae94941948d470098d502f9f3d7266e8dd6dc900fdebb7f18757ea14554c58a7
  hyperparams.yml: 56ef0307ed9702874827925a4019f4119b18c75d027e11fcfc907eda5fa7b53c
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: 4a1b1e66f9d58f004ee6680ef4729a5a755bba095523b4a38c0dc8947120f862
