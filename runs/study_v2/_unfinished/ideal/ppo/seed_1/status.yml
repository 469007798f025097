state: interrupted
run_id: af1ad2b379b74aa980cee87abf2b34cc
timesteps: 3952640
files:
  best_model.zip: f31391e7b56f841b0a367e3d32cdbd0777a9bbfda69afeac8a221365b87d3d5b
  best_vecnormalize.pkl: c3143fa89b9812c6e60927e94769ba4e52847392a61d2225ae95437cca62266d
  model.zip: 0f61c48f3fb882c64b19522d1ab17351f9fc4fc7403e993a0698f2b6cc86e60d
  vecnormalize.pkl: 1b433ab37e6e3661a9dafe67c66fccf7e628fd7256f1f9d0f1a4f25ff1224f25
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
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 626de0f0aec1be2e88af92f632bf3ee2afa07ee27c37dc1af8a2301962078b1d
  hyperparams.yml: d7217656c66e19d8d4375010df8625ba2c84174bb9df7819d1b996f5298176b0
