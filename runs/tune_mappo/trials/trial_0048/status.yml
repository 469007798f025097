state: training
run_id: 1dda6fbde0a04db1ac915673da99c449
timesteps: 256000
files:
  best_policy.pt: e46e02b09707fc5fae2e0c575d502da5387007cd670d7859a765e64f68abef31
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
pid: 5601
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 214b22fbba47a37415af240f5ab6b34125220970c6c0babafb4424f6c65443ba
  hyperparams.yml: b27c4ddde6556f5b221fc51f81203d2d7a52030f72fb9a062fb695cd38d44903
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: c3585ca9f1ccd0633ffbb5f01f8ca0aef6e287648655ddb7ff416dc566dd328a
