state: training
run_id: a089b7305095423685ccf84b8d2084fc
timesteps: 348160
files:
  best_model.zip: cd0b775cf52faded2ed0fb36fee1d8c162953f5702f2c7e9d1f693e61599f0ca
  best_vecnormalize.pkl: 2ed74f1bc17bbd1c0152d79eee62dab3c07700c667532fefe3b09307c6d6abe6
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
  args.yml: ebef4fe884aa8c257df53f7c995c50c78f67919cd2a74177562ffd995b661065
  hyperparams.yml: 28b5e4d884e05c1184011e74618c289348f4fe7da7f53bafb6869f30d730e4a1
checkpoint:
  path: checkpoints/000000348160
  timesteps: 348160
  sha256: 1c121aa0b810c2fe5a6c5609bc972599dcb128f9aa41baabecd366406ed51995
