state: training
run_id: 655c0fe8bfb9403c86f313b95696e589
timesteps: 286720
files:
  best_model.zip: c1c788ebdb59441093a0067b72756bac0b5ee2d4077388e0a3cf1003ec04e8cb
  best_vecnormalize.pkl: 80790302d68956ad521d99c5908ca49264ff93c31c7b6c4f6f3c1be89ed4e47d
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
pid: 21096
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: afbb38a64c9524a483807578e8a24585ddc40b44ceeea0bde05139ad22957690
  hyperparams.yml: 4045037bf017358144a27f05b8b54332b778412865143307028f2af8febfd2a0
checkpoint:
  path: checkpoints/000000286720
  timesteps: 286720
  sha256: e12b0ee651113c3e6ce0cd0a48c8b772e8040b3688e64750905d023620c368f6
