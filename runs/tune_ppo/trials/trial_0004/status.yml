state: complete
run_id: 2d2ee492370243179b9e830caafbbff8
timesteps: 2001920
files:
  best_model.zip: 07e64eeeddfdd33f28bf3846c3b3c5b0071a359096bf7a5b46ce0e2c27adeb63
  best_vecnormalize.pkl: 15bc19b3724e9b5bae8b31e16c5b15fa46fdf7022240cda3ba1d464e5051d1ca
  model.zip: 0e11f98ea06d4e3a1075b44863705300334899ccbd294f64ed3c0ab98f1dbeb6
  vecnormalize.pkl: 2b16d1f2005190401914514efda15fdf67b8ee19b605b280f3a5597b625b83d5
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
pid: 15515
host: vm
records:
  config.yml: 3b5512093b9ca485e6eb53b9d83d221ecd207a3fef46cd9a21309e4cf40139ed
  args.yml: e9e689be0e13000052f14bfecdfb7ab68063e799c2829e144b2d14aa7a4775ce
  hyperparams.yml: 08737e5eae7ea49f9f9302a3d3d455e2e36243dee51b7eb84fc4f3e35e7a2b02
