state: training
run_id: a3b23ce4f6fa4fcf871e76ca58c7b574
timesteps: 348160
files:
  best_model.zip: 7ef4b5b4b846b19c1045623127af06f2e81332fe53ac058c363395ae59f657e8
  best_vecnormalize.pkl: 4bd7292fb62d4149d73a8ae1e3725e08f3e1830129028eadfdf5857233f4e5ad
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
pid: 2855
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 1f5961d0a9ab9c3d7f6b352d588b914910cf2c01f3fe989ab68b22ae47b88f73
  hyperparams.yml: 8f8ccb64cc1da21ff3313d93c079ba33f6a8b4695ebfedac0374b098b5d73f1b
checkpoint:
  path: checkpoints/000000348160
  timesteps: 348160
  sha256: 02fd2dc4acec04c57573457045f0da06c6286caf0e7f092f01af533d8643e5be
