state: training
run_id: 6a0b9ff293994c0ab66c4e05101eaaa1
timesteps: 0
files:
  best_model.zip: 16e55fe31ea47e11f71ed6bde490ec96d1c936846a6800aa57b48436b2933ade
  best_vecnormalize.pkl: fcc57d891368af7a6830efbcd9dbf6da849e76c55b958fe5a1612e9caf3761ef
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
pid: 9729
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: ec965e14b854dd0a4e7c239e959f2f5cf2c77b0646041bc44dacd13ff3d676eb
  hyperparams.yml: 0433d60c9009bb73a75e96952c937eb596891b745c59784cbeda2b5b09d8eacc
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: 18bbed56469991330f9dd3167099633b41838d536b981b470411ecfce741795b
