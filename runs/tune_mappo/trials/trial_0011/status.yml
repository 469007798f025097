state: training
run_id: b2f7392e9da34f4397da248090321b40
timesteps: 256000
files:
  best_policy.pt: e86c0495f70b0a11e2d31db424341216b5c3a3b7759076cf2f2353fd2aac8014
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
  args.yml: 16790250a85eda2d7a3ff3cafacce22864a96bd67fbf3bdad0e2567063d06467
  hyperparams.yml: 238dab9ba5c0be8ebfcda1ce4ca574dc8cba545c81c84bcb413c28bdef0b6cf8
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: ea123f519d7f2f9b109e0e59d95d3cdd442197e3ff48baa54c73541571387fdb
