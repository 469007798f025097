state: complete
run_id: 6cabc9d8bdc34aab87bb79e6e5281e63
timesteps: 2001920
files:
  best_model.zip: 2e9ba9c21c8bd23eb2879a7f266669db25cce7ae63d59bf7b8710fa6614b3424
  best_vecnormalize.pkl: 386c59eca4304c45252507d5e9132d065f3e549fa008ff569e8d3e92025894e1
  model.zip: e6f5af4835dddc1191f637d9095bdbfee179f2f0bb46cd1dc0240f26116daf52
  vecnormalize.pkl: d1de59e006c4f97bcaabb08c6f6be6e3f729bcd7a4ebb6003b051777618553cf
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
pid: 20965
host: vm
records:
  config.yml: c8272f0eac6d72fc1475dd3462cbdbb336eb4d40da0b4babae99ec5109e5a4eb
  args.yml: a72e95bef36efae778a87db0c3795324329cb88e836f8272193e777a13323021
  hyperparams.yml: b1c8cecfc51d4cb4c48962c4baabea4e4c61cf2b87b2fd48cbe52d4a819f3b1a
