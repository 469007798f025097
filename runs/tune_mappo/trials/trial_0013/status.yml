state: complete
run_id: c45e827442824dcc91d75499b6e8cd6d
timesteps: 2048000
files:
  best_policy.pt: dd4b375a835fea6bebb24a86374dee3cb29e57759ee198245adb59b7c2a607b0
  policy.pt: ecd2c1af05bdf5f0abc66656510ca9ce1e91d9092bf8c8eae030e21d0497cfc5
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
  args.yml: 8c0ecb8ec7e87565b045cc4e181fa3d24d711e2b0e5b30e704a639003cd1403c
  hyperparams.yml: 8740936d07037d95039770a7e2a76fb3e4ec75ce6d655d72d9f4467dd15e6bde
