state: complete
run_id: 5bb8a604b1fb40b297d3bdefaac3467c
timesteps: 2048000
files:
  best_policy.pt: b8b06315cc5f2d50b766cdfdcf028b35214e567607a787c1d362e9e6e0a6d18e
  policy.pt: 78b826939f77d25caa6a7d76040dfd598735660350a4aac8411b4e458fd920a7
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
pid: 6276
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 2654cb078f472deaeddd65b6c2348c187cb06f94d0c48204db8bc7e09e1dcbe4
  hyperparams.yml: 579496fbe8d45c23442d1300633293da7266cdb39e6d7f52dd11f362915bfc0a
