state: training
run_id: b56bb93926de40978e350ac1cbf5a198
timesteps: 317440
files:
  best_model.zip: 7e6b99d19215a393a23164a49db65d907a5c270ad6f94ad304ce370966b76b4b
  best_vecnormalize.pkl: 433cdc14ff52c0d5c2803c0d074dac3f05b2a381cb30fb9c844a3e39be40d7f6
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
pid: 3489
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: dcede56cfcc7f1d10feb2b27416f3cc991433d351e3635e2a5befb770c7be8ee
  hyperparams.yml: 0e005b879101cde406593ea8f0d15c5575926cefff1537cf9980af7d867582b5
checkpoint:
  path: checkpoints/000000317440
  timesteps: 317440
  sha256: 52e04b8ed5a6f663e54cd0fec8f3bada0fb9520bd2a14b5a593ff0f04b3c3063
