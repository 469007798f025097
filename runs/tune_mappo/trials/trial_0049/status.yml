state: training
run_id: 40bc835b39354b688598919e1dccb4fb
timesteps: 256000
files:
  best_policy.pt: 62eacf541d7bd5baccb15cfa1fae24500e0a63a1d99f11bdaa2f1f8fb6a6bbab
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
  args.yml: d19be7134ebe66df56b68288013cdaa60df67e50de10ef6ebba12c341ca1fedb
  hyperparams.yml: b248c77d2c0db1514f33c2323ec0239a5c418b549fb967b4eaf1275cfc1de473
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: 0477764a7581e407f48939daaeb368ec8d0d79c28bf9351230dcd158eb9f0037
