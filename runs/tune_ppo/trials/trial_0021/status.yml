state: training
run_id: ffb260ec682a417eb63f4687b99ac7f6
timesteps: 348160
files:
  best_model.zip: 9e4b5ce45a2457f0910546b00a299e894e46affc989fd0c297dbfa1e646fb872
  best_vecnormalize.pkl: 687fe90cd4368986bfd930ae945b83b12c265918f15de649a06a4b46be269ceb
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
  args.yml: e93eee9ce057c3bf2a56884433c48bbacaa0fd9339ffba2974873fae2cc96f77
  hyperparams.yml: 1621d50e218dbe6d1cbd76050931a9b4a49618592117eb217481de0deaccc8ca
checkpoint:
  path: checkpoints/000000348160
  timesteps: 348160
  sha256: 983e21a4f165997c8c917d1bf1c8c5bd3f132e34648cab1f68904d505b205e98
