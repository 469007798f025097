state: training
run_id: a90ccb4c02e4473f95f14f818ea0145b
timesteps: 312320
files:
  best_model.zip: b487ccba3945d6e04db87ff99f78bbdb5effa86e1a8f9fc340d9e0f6b7269a6b
  best_vecnormalize.pkl: 26f3c2c893e5ee9bf08a977fd23f899f77dc1bddf0b2ad64240facebc234c956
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
pid: 21096
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 1e88476c3a6796dd8a1523068405586b5c339e587669e7bf0d3058081e01eb68
  hyperparams.yml: 2daefdab48f550b1306afa03c78bb3431aa89992aab1872d1ce0fbb15b2a6a5c
checkpoint:
  path: checkpoints/000000312320
  timesteps: 312320
  sha256: a622ef055f634ab7cc92fe96aac1854abfd4365b20304743c1dca66ffe96e1d6
