state: training
run_id: 86eaa64a26c64b80951342365739bae0
timesteps: 798720
files:
  best_model.zip: 40180f9552a424c797b1c8a772c2aa605b4c38144b9d70dc6b5bd8fd8de3c927
  best_vecnormalize.pkl: ccab47e287cf46ef586f7ffbba03756b0122454ee5059d9e1981d68d13077c8f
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
  args.yml: d1419aeda575693502388dcfd6950ce5b589959c1bb70e2d18d2634d140faaa5
  hyperparams.yml: 80e72018c61d6437856322b5d7ff7cced91eaeee06eadc7fefb5bc16abb5a4b4
checkpoint:
  path: checkpoints/000000798720
  timesteps: 798720
  sha256: 65475c0898f928a9d3a066125f410522fcabe68ddb900fafabf94f95b74b83a9
