state: training
run_id: 7b6770449d8f4c9c8e404654d59b3c60
timesteps: 348160
files:
  best_model.zip: c6635073d3c57ebf7b669d9d88a642c8eab52aabf29b0f001637ac795880b63c
  best_vecnormalize.pkl: 68b17f836c9f13ce5971838c1ed83bddf4d9ca567e0c5bbeb60906367fb9ef6f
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
  args.yml: 88c08855b25d25ef3efca894dfea12a4377db423782127e31e568c2160315452
  hyperparams.yml: d2c9cf848fd15f592fe5e66ea5636103590fc02b3f67c7ed931aaca17c27e227
checkpoint:
  path: checkpoints/000000348160
  timesteps: 348160
  sha256: 8e34db1b2bc4dbe63173c640511fb380eab850c82d723ba86d41c950d7273871
