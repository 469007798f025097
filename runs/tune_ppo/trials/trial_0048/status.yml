state: training
run_id: b0912f9ccddd4835bed879e42fdc20dc
timesteps: 368640
files:
  best_model.zip: 70f4dbfd5e88e8edcd266ff00f301bdc85c6b8506e1a5a25da705976f891ee04
  best_vecnormalize.pkl: 3d40d59517bde5bdd27dd4825bbe3a3953a9b14ef95a07704e0e70185f430836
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
  args.yml: 815c33a01fde88205bd5d76ca38f4f66665872eebc5928c2cbc7157e6f593435
  hyperparams.yml: 441c7060a783ee4ea7b79d22ce8eb2be6cf2ff3bbc89df0cf8bb117a06af60de
checkpoint:
  path: checkpoints/000000368640
  timesteps: 368640
  sha256: 788b94ea1498660ea67980f80d41a1dc4ca3c3dd72078440a14aaaa137931c67
