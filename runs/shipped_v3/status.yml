state: complete
run_id: e11b656028a64b6ba7d52814af0b3466
timesteps: 1004800
files:
  best_model.zip: 285eb7499fdad5e28cc5563bc2c1f25047c01b6a69c860716f5939adcd2248a4
  best_vecnormalize.pkl: abe6816c72f71eab5193ad0c3a00ad193c30363b3a273df575933a73e2bb0a36
  model.zip: 34df7fff09bc50abaa56c2ede6965fd1d0a8817f348b82785fe68a6ff440f42c
  vecnormalize.pkl: b547dcd9eeb0496f3e86cbf67d45f37db397d10618e9a3a23e39f86e29898465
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
