state: complete
run_id: 5d10b83ff34e4476b756bd1067cd8784
timesteps: 2007040
files:
  best_model.zip: f508a2058d2f7c5b05e774bfc55a2b0eb6872297654d797020935c5c7ed28cc6
  best_vecnormalize.pkl: a471d5c5fea6271b9a5f67cd9ad4c9d167f0bc91de508b728f31097443c5d95e
  model.zip: 8bd124869bc68a0f2e15180581392399b2754d5c64f650aa7c0f484d00e45308
  vecnormalize.pkl: 10e3ef136f830788166e318347c2508e80035b24e0598b8e0e317a84cb457ce0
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
pid: 15515
host: vm
records:
  config.yml: 3b5512093b9ca485e6eb53b9d83d221ecd207a3fef46cd9a21309e4cf40139ed
  args.yml: 174cbb4e0680f6d0f8d33386238519383460782b6b847348259cffa91a487f11
  hyperparams.yml: 5fedb040d2f4350510dcfb9e038759e8123539aa42f4e23c97e35de2e51d7bcb
