state: training
run_id: 5eb998cb5a2f4eabaec7cd4e6193d665
timesteps: 204800
files:
  best_model.zip: c3dbab34be70989500e3fd3bd9cd359157a66001246187eb5cf571384e59d8f8
  best_vecnormalize.pkl: 2fb0cbc4f3f770ff063ed2038d9f5b3b45ff6e21211cccc112f84f635931b13e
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
  args.yml: 1657c8243e1d4e5cc246bf161ea10690c27b131eb0846eeb4d9d01bd1aa74823
  hyperparams.yml: 8207ac2cf0d57c3874e9b4b115d058bde4a64536b72000dc493b03cc439b1876
checkpoint:
  path: checkpoints/000000204800
  timesteps: 204800
  sha256: 6596f868b2d9cf9d69d24dc2a8e1da3884bdd923581aa26ecdd3167545f4f53d
