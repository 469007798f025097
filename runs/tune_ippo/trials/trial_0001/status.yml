state: complete
run_id: 1fab43aa2986499f8d87281800579fbd
timesteps: 2048000
files:
  best_policy.pt: a859fa065e86618dc0bc80d92fe9a658961c6617a795542b202a969b1ff8f167
  policy.pt: b44204422f879900f22d44a3d3754c4bec11b5c78454c22b6a84f48777742047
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
pid: 6276
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 5b32598328d3416bd8b2b03c632afc2ac17bf3b7f449890400f97e42da5eec64
  hyperparams.yml: d19cb9750b32d568144d16138dd72acf0bee76fb6dab9d0bbd3e5b771636e1ed
