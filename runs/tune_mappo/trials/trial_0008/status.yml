state: training
run_id: 613ac08ce162464f8e4e8d13c883f073
timesteps: 0
files:
  best_policy.pt: e0542d90bbd3e552f0902ec215b59bb85cf9bf113af7bfd52bbc0275c194887d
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
  args.yml: 2ade1d6d4745552f979808e19e1265b6b5a07c0762dacf6c0179ffff97f98b0b
  hyperparams.yml: 8e44859acb4163b3893e5ca615d64feda5dd07375cdd1b8771282cdb03b47dc5
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: 79690aba31c8ae99fef4b2adb19fde194daf1268ee6862b5c17856ad710e5703
