state: complete
run_id: fc412c7c1ff444ba8cf2803375334699
timesteps: 2048000
files:
  best_policy.pt: 903f10decdad9bc743582cbc8aea07fc60e4c60fb3f12b59f671ae635a741af0
  policy.pt: f367980cfb60fa79a3b4aebded1c22c5fbe558c43567f9cffca55cbb60094447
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
  args.yml: 092582c5c6d4d7b977b9238df7dce523ef4296fa7f42cedb5cef4ce4ce7b9247
  hyperparams.yml: 6a860a26184327393ee9533d64c556289253b3e3578534332e0f980f4afab409
