state: training
run_id: 889667168014445b8e3f8f19717637a0
timesteps: 332800
files:
  best_model.zip: 072ac6851d29a81d7be7c33a8efb921c9e4743fdc1b78d1e708d49bb366a49aa
  best_vecnormalize.pkl: f1be236e0a68698e81e7c6e0f0c32eb3305ebab51138a56e58fa7da019a35394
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
pid: 2855
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 3dbf0ce69eec574f9fe6333b9665dbfd1fcefce98e5ff46a52866b409717ea1e
  hyperparams.yml: e0a26643f205ab3be0383102ece0462c8bd498020131c3a4fb75008d0af657b0
checkpoint:
  path: checkpoints/000000332800
  timesteps: 332800
  sha256: c53cf741e0a02d5ab23e923796c8139ab37d26705468faff99fbffe62584cf1c
