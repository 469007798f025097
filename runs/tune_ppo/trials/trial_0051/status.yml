state: training
run_id: 71ee43c8d36b4ef3a1bedba87f70d3ff
timesteps: 409600
files:
  best_model.zip: 9f219c7a4349a0004cf29ae553178bf461c17f0bae3970b4dc03684d9b43857e
  best_vecnormalize.pkl: b70e447a910ae71057c04b4a65a2ef9b76ecf7d4f3d2dc0d23dc2d635f5c6a4b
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
  args.yml: 3fd7bff5f9d2e84a6fb3356fc7dfdf5d4197aa455eaf77481de6fba3313e31b6
  hyperparams.yml: ee747ccc26e801c7b8905a3ed12b97b5b488e527ab764b563e1bed73103d7db2
checkpoint:
  path: checkpoints/000000409600
  timesteps: 409600
  sha256: 48feda339b25a8c61a3a9a7dc5a514bdbd8b510081bdd00dd4f1fbb82b5b3a1e
