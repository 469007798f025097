state: training
run_id: 184ae38714ab4c6286a0953ec4059be0
timesteps: 312320
files:
  best_model.zip: e1b587ab299dacfed841e2eca9e6f42fb12337f20de71708b8b88cae38f40811
  best_vecnormalize.pkl: 6ec00ec54970445e4df1a960bbf17f83d9618bab9750e11869dffcfc116c9eb0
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
pid: 5877
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: cad93c265f3815d7267f65f11b6984dc5d0598cafcf3aa39f6149fc2d95b7694
  hyperparams.yml: 849fc2e20450697e073813be5a746517379d2a37876c06809990a0bedffac8f9
checkpoint:
  path: checkpoints/000000312320
  timesteps: 312320
  sha256: 4fae21d39f8e7b21d748304eeefe22654ec09c333065a6fbc5b71ac28ae9bde9
