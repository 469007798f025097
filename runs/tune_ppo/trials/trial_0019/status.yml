state: complete
run_id: 279b12b73cfb4f91bb00497c1ebd5122
timesteps: 2001920
files:
  best_model.zip: 803e3db5aa684d37acc0e10782661fbab2760abccc0f7bb27a39fc2fdb93aec4
  best_vecnormalize.pkl: ea66f73fa47e5737ca96c03e968008615957b1c16bbd7e53dbb29b10d2104286
  model.zip: 28cc50e7f125e08f58ff67dedfa728df1a471980e40e61b5153cc2806e109930
  vecnormalize.pkl: 474f69c13760358298d2cca8a36c819da30bb9ead6cd26f44dff2c02a566f17e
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
  args.yml: fe71db857aa7a21150f8056613e521f95dd45f1315a3cfb7a864808ae541d3d4
  hyperparams.yml: 449e12dd8d0c2eb0914f99ed1cac9d39d01e216542e8b5470c36ae33a800093c
