state: training
run_id: 54d1cb27f6364fbc87eb77250605c3b4
timesteps: 320000
files:
  best_policy.pt: 771de6871a8b9ff1aa4d4984c6ed01d5d7414638a84d6c268da93394401bf7b1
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
pid: 20963
host: vm
records:
  config.yml: c8272f0eac6d72fc1475dd3462cbdbb336eb4d40da0b4babae99ec5109e5a4eb
  args.yml: 0180ef4a698551fc8e5c8ed8415d079812e4f1da44cf8d175e2fbddf5aebd70c
  hyperparams.yml: 1c6e8703ddb1c4d36871177fe636f53c8eab68fcb2b08f0ef6635dc62cfaffe0
checkpoint:
  path: checkpoints/000000320000
  timesteps: 320000
  sha256: 28da738bf59e28b4604bff5e162ebae12a1e456d0a71225b778d5e74571e2ade
