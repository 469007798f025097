state: training
run_id: b834773c981a486a9a30630ac7b64818
timesteps: 320000
files:
  best_policy.pt: 6cebd1dc42740688f02241eae88ac4a6887324c7455b89e547a7a1dc36309d53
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
  args.yml: 0d5675ec229620c18da1f75dde2e4ac6f6b3ad358ed87f1319e1947f44251bc1
  hyperparams.yml: 54c4cff5ffafb6cc83e56f4bc83fa40daefabfb5ac9580b5034a323add3a7692
checkpoint:
  path: checkpoints/000000320000
  timesteps: 320000
  sha256: 25bd734b622473bbcc68be61e860d9f7a4ad624d33e9adfe30bd85f736612b20
