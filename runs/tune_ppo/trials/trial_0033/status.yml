state: training
run_id: 33d9f4eae30f4961959dd523d5b549cd
timesteps: 204800
files:
  best_model.zip: 762c492683ea02852429a0f8468df6d044e78895658caf775703299e52c29888
  best_vecnormalize.pkl: e3603182964e043282a78a2293f776e7d3aa438bb69c4d0bf80118b07f983942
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
  args.yml: 5c7664cc54cbda612b96d383a66b3a822bdfe591a7bdee4f22c880d80ad9c89e
  hyperparams.yml: 75c512a45cbae280750ff664105eee029c1d639895091cc699d3c89a650361f8
checkpoint:
  path: checkpoints/000000204800
  timesteps: 204800
  sha256: 4d0e3e0df9712dfce05b12655546c8f58cbbc7aa5d976c783e3ac41916a6697d
