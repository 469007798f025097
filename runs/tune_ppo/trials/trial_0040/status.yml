state: training
run_id: 4e58c5afd81641e092ad3518001b8664
timesteps: 337920
files:
  best_model.zip: c64f4f84bb306436e5d9c0ccc307a6e29147bbd5c1c8ed2a4ab512dcf4e3a891
  best_vecnormalize.pkl: 854afbda0efe47953f61330760f0110f7f2b756e4935dc195a4714799bf81f23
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
  args.yml: 0c7a937106aea824cb498b79744d2208c4ac331e8d409c3fd4c8ba0fbb02240e
  hyperparams.yml: a3d6df85d59a17fbccce4b7aba9c3839f3e0bc79c2092757b0d70c4508ab96ce
checkpoint:
  path: checkpoints/000000337920
  timesteps: 337920
  sha256: c89f28ef73dd530a6ce23292adc9aceba68ab5a2ff7e7a60b836b62aca98443c
