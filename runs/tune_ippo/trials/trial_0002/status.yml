state: complete
run_id: 0b3bd7d51e3146209e773bf226b7e5cd
timesteps: 2048000
files:
  best_policy.pt: 39ea26f02320575da4d695eacd9f9e6ceb730d1e4fa33d7327d308aa8d99d19c
  policy.pt: 8738b7b2870f33180db9e3fa08ffdb39c6f673cd499fca3ecd259662a664d7b0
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
pid: 24399
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 944d1f03a872d7b5b23f8b3aa8198371d9ab3d9f75fcadcc325eb2522b152407
  hyperparams.yml: cc951d9b27f6b0f1501cbda1bb27cb7b257cd42079fab954485bbf2d642df60f
