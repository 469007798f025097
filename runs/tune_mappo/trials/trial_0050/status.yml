state: training
run_id: 36e750c3d82c4a90a4b176dcf9a68858
timesteps: 704000
files:
  best_policy.pt: 5608c428f580fb6989a4814676fda08ea59ea8ada1b74ae877742173a5aff3fa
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
  args.yml: 89ee2ea68a292a8fb369002cdc90e9ab863e6824cf234cb1655281f5cb4b141b
  hyperparams.yml: 857719656a0b44175b5961dcb560105836ad96287eb88000bbaa2fb18eca0094
checkpoint:
  path: checkpoints/000000704000
  timesteps: 704000
  sha256: 82ea4bdb6aee29d83674e55a2a77159cda199b4e10ac35e08688718449be1be4
