state: training
run_id: 6698ee86c0f34f0a98782cfc421fee17
timesteps: 256000
files:
  best_policy.pt: 5298fa368e8ce56fafd0096ae23750bc77a6121a694c90d772dd4a4c7abfd596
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
  args.yml: d73929655187825be87eec650ec28517716baafd43ad9930242c4a2ed0b0f280
  hyperparams.yml: a9bf0329908939dcf175fed9ef5ed2c3ec599fb9f41e23ef38cd5b835ed4c8d1
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: 79e327c3f5881f6b95ad40bb7838b23f7025ebe41bbd228f851cd0790c481c22
