state: training
run_id: bf735aaf7808409984bfcfd2da88f0ec
timesteps: 343040
files:
  best_model.zip: 872ac6189cdd4f95f6f99b5cf9443a4630e36f3711db566433eccf9a4568eaba
  best_vecnormalize.pkl: fdc80f72699b4bfe72f66c46e0f81bd6a82f65bd707f535c64006566439d6ecc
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
  args.yml: 7ac456bd1ac453aeed9397da9e16e8e41f10a8d4f728dd5542907d8136553438
  hyperparams.yml: 2e2b90110fd40fdb3d081e674e6499c2de4bcf3871b3c81bc02537c0a5108105
checkpoint:
  path: checkpoints/000000343040
  timesteps: 343040
  sha256: b9d3c7f667a1cc52d5e1fe1e17bb195bff14a2dfe7f939dc720a4171e00fb989
