state: training
run_id: b2a190a47b59443f87575fff9074cec2
timesteps: 378880
files:
  best_model.zip: ffd95316df11c54d978e8a637e9135f3085ea78d618448482eef198e375d067f
  best_vecnormalize.pkl: 875c60d8792307676e974397287f450a8ca0b7fd6ebe799078564ba72de8be44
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
  args.yml: ad96a6984710e63f555adabeba1e5a6cbd36679fc7b38f73db7e8f6ad63ce69e
  hyperparams.yml: 2d91db963902b21cd7bc54ff51a8dac46fa76f65c64d506840dc0e2fb24ae4c8
checkpoint:
  path: checkpoints/000000378880
  timesteps: 378880
  sha256: 0f75dade671bb0af4c0e803182a8e4c43ade4625bd8ad2934c4c5533b202359c
