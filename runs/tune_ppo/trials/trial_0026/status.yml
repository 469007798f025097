state: training
run_id: 16f3178e4555442bbf45a8fdd49c9719
timesteps: 215040
files:
  best_model.zip: 0bdb64b8cac8f15e9fb98e80cb8eddaebc6b3629429463498649cd87533d4bbf
  best_vecnormalize.pkl: eb94015ac0bc99444fb4d8579fbea06ab4eae288498ce0dcb2dc8b402d864916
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
  args.yml: f9c986616acbe4bb467dc34287933009a326958325f172ee1696f6eb7c30317d
  hyperparams.yml: 41aa6d4b3a72977c6f2aad7e3394a5cb828e19f7b0a1d1a08f49c945aaf7bf73
checkpoint:
  path: checkpoints/000000215040
  timesteps: 215040
  sha256: a8f8572c4fdc3b85560332a882f564ba48ba43455acd4a2768cb787874de56ee
