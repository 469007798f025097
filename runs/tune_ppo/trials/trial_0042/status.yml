state: training
run_id: e15c9e9ef810430e857a4ce3b37d7aeb
timesteps: 399360
files:
  best_model.zip: fbe461e3f962032aa164fd37e9d9ec952b03a197636b77f3adfe7cc78e9100fc
  best_vecnormalize.pkl: e61330a17d1a715003e4f0d0b0457f103c6884b3cee70e4faf723e436bc52742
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
  args.yml: 44e780d490b21ae4b88cb38eb819702bd09232c2e33e8c8a81315c1ba34b186a
  hyperparams.yml: e52fde5212ea3dd048e30c32c305d41f7fb872cb2e67696dd477d0e51756f4b1
checkpoint:
  path: checkpoints/000000399360
  timesteps: 399360
  sha256: 204abaee173ea37d98db6db5ad3484fea093a546515d6ebb519cee1467639130
