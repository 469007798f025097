state: training
run_id: e2b3e8567a504f1e8b5bea9233810f99
timesteps: 317440
files:
  best_model.zip: fabf79dd93f1bd4fddb91dac2136f1723c6a5fa4f9f43852705932a3169df608
  best_vecnormalize.pkl: d182332992e2fca89717ab0b61c7053d39959900442aefb10c215ecc5011f8c8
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
pid: 2855
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: fbbc1b0651ec4868804827a3e4bb7762fea74db858bc9afd744a6fba248e25d3
  hyperparams.yml: 5d63ee9ceca344c4cc040e83e61e24e900a01da1487047cb03b51cbdd8b298c0
checkpoint:
  path: checkpoints/000000317440
  timesteps: 317440
  sha256: 7d81314a0fad741e0a2482873ee49545c58b265fce3aac6d455688a98398e392
