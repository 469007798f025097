state: training
run_id: 47c71dd476c3442fa18fe5612a579424
timesteps: 317440
files:
  best_model.zip: 847ca1cdeb922b270e32e711a7f99e11c8bec4cf7a023d0f4f91b1d06a06c028
  best_vecnormalize.pkl: 6ed0593b3b299e3d5f9592cfb5e930dd0ab6c06a3ec8682f4b16473da7e30280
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
  args.yml: aa31429dfa29fbd09c475742ceea646736c70b47f6cff2960a0a282b5067ada1
  hyperparams.yml: 9d95dda9724ab4aa2abe32e96ffce78b88c5a82d0138efc51235e4dcdd45fe35
checkpoint:
  path: checkpoints/000000317440
  timesteps: 317440
  sha256: 21682ed7e4ffc4953277aafe66f8b5588b3219e7e37b685876d8835e123a3f73
