state: training
run_id: e450bcaf1a7c407a8d2c98a9376edfbc
timesteps: 348160
files:
  best_model.zip: ec6bbbd73e03dd6931a1bf73ba280104e6945cd48704719cd2de16c7ba17ffd0
  best_vecnormalize.pkl: e8c7f54c9171812852f8bd3aa6739ee4b8f7e403d6c9544b2938a77d8107cb3d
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
pid: 21096
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: d67504ed5617854a33270cccde9bae53321531b7eebb74c51d7168a2270892f9
  hyperparams.yml: d6719382e8b403c352cc962a8abd0be152284693524378c6f29c33a50736232c
checkpoint:
  path: checkpoints/000000348160
  timesteps: 348160
  sha256: 8f5f618ca276a0e5eb606ce0c79a5c595b54ea501349135adad6d044c2a39f89
