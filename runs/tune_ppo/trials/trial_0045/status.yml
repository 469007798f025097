state: training
run_id: b1b8486670854c249976e07064ea875b
timesteps: 343040
files:
  best_model.zip: baf918502bb05bc63a105c09acef3e8d8b37e03228cade7af1332027d480d117
  best_vecnormalize.pkl: 948995f1858f2ab512e709bbc387280622be6977da9ea75619440efb81f899f2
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
pid: 9729
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 57a09ce8ac316085e66ec98ea514b737036c012b910e7cfce6eca3970ed8f70d
  hyperparams.yml: ce790e7bfbbfca1db476d07e22b438299b2e4175e1d4d89e635612817ac800c7
checkpoint:
  path: checkpoints/000000343040
  timesteps: 343040
  sha256: e857c627c60db28761e57c37f6006e6c71f5abbc62cd599af0a512dbd4bef4d8
