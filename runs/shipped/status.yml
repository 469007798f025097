state: complete
run_id: f74298037d684362a444a6fae079df82
timesteps: 1920000
files:
  best_model.zip: 9d199d7f4784b03873d6714b6cb2a55ed039ff0067ad801d6d9e9c2722e8eefb
  best_vecnormalize.pkl: cd272681d7cca45e7cce76140d10ff03b8224f286df561b9c8bdc0f2607641b5
  model.zip: 7e7bdf393bca6ae30a51df863c4a7a82231ab932186cf58dff23cdae1987a9b4
  vecnormalize.pkl: 7ca147a13a87d9e7da22ba1798438aff30d372a28cdf75b2577f4c80ae9cfb67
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
