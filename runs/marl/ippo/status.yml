state: complete
run_id: 74e9de10b84f47b19152831aabe67301
timesteps: 3008000
files:
  policy.pt: bdd760ee87f844b06d09a2f0ea408b1263335ecb247459a221925c7e0f76f523
resumes: []
software:
  python: 3.11.7
  machine: x86_64
  swarm-env: 0.1.0
  numpy: 2.4.6
  scipy: 1.17.1
  pymunk: 7.4.0
  gymnasium: 1.2.2
  pettingzoo: 1.28.0
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
