state: training
run_id: 415208073ba64439a02874b54c5d5ebb
timesteps: 384000
files:
  best_model.zip: ae09a793c0d945a4dcf51790fd1ff57638b98cd7071bc51b9a0558ab6bc5a250
  best_vecnormalize.pkl: 2e3eb122f330221c2b83d7586120d30afb78216bd603bfb980619157c6f1de6c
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
  args.yml: 534c7e0563fd013cfd2372deb214f6fa2b48fa29557cbfcb76f2cf457894c40d
  hyperparams.yml: 9bd8b3f0699985799b68c6f306a472214f948ae0c7bd624c9385afed88de06d2
checkpoint:
  path: checkpoints/000000384000
  timesteps: 384000
  sha256: 1dee45094c1d2577af3fef8aed7d4940445fadf7ec010fed604bd331dc76d2d7
