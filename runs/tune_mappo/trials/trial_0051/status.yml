state: training
run_id: 51266ef42e4742b98bd85bc2be32bd59
timesteps: 256000
files:
  best_policy.pt: a962cd19ee3e6dbbc423074eb56e9190e38999cfe18f722305f0d7cf36dd2261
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
  args.yml: 017d73c13de78b3776c6f43af2a7529a2c949a51f0ac6c0cfed6faaaefe03b3e
  hyperparams.yml: 7cf80f1ebb2791056afad1eeb637731bdb573fd8d7b493e19762062df96ab496
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: ef552c2ca0f50e2eab46cd9c9cfa4d0bc5c87358b136fdba87b5598d99232d37
