state: complete
run_id: 06649c4b31b94aba82c25bb03f4d5833
timesteps: 2007040
files:
  best_model.zip: 57140a0894118a1153c5995ddd4df7540e3263edfdbbaad55a9d1d79b6efd4b6
  best_vecnormalize.pkl: 7d203498d5a802114aea42e91fffa3b631f0eb8d922da2a4cca924004553bbe0
  model.zip: 597abe688b0e5e6fd70743ee5a94a363d7738103686f79c0d758914892676eb0
  vecnormalize.pkl: fc2b6045acb5b5d19528929f463b9a8b59ff9925c158f2ae7d3d17f1adf5a8f0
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
  args.yml: 448eb3bf1d72239eade244612e57f94fa92c66fc337242a3c112662f2f2483d2
  hyperparams.yml: 0b33be44152c556861317c2ed467483eab5b452411301e4b83069e4957120665
