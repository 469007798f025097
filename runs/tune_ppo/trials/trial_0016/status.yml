state: training
run_id: ca299105958945779869654257d014e6
timesteps: 389120
files:
  best_model.zip: c2f29d445082b11d4fea42f6c6b9fad831d787b1e6823de776fd8e9ccfae433e
  best_vecnormalize.pkl: 33f08f9f64f6454e7d810d37dbc0cc803bc8ba57fc9e206837f85bd710bc9e41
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
  args.yml: abeb472d1a460cd58feb61dd71de9105e39c7b3c82ec55f3b1dd2d09df6e6f81
  hyperparams.yml: 222a3b14351de78ae970808de0a35b256d53e980dc408d79bb9628c13378db2b
checkpoint:
  path: checkpoints/000000389120
  timesteps: 389120
  sha256: 249a01c9b32a9b4971686830d04d8666914a1632c46c5e1f6b93da5d8e9b6057
