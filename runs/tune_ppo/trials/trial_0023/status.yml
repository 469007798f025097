state: training
run_id: dfcae45f4b344a7c8f3a9b79537e91f0
timesteps: 394240
files:
  best_model.zip: 609da09cb12ac914e945cd0cba523c5e10de514295a3af584618c1f9665c7249
  best_vecnormalize.pkl: 3603f329bac12a024b173db5b4b59b5f9f428ab7c309fbb12bc4298622cc013e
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
  args.yml: 307731db4e40887b8f51f0efeea61d62d2da9222c6a3dc2146d70a9f2f81e878
  hyperparams.yml: cd2a3f6fb964eae0546525d99b0ddb503f609b2eb07532db13edc0de96262142
checkpoint:
  path: checkpoints/000000394240
  timesteps: 394240
  sha256: 34c024c4dccb66d3468a4c88f3b915a4827eeee5de9810b75449209f1b49d2ee
