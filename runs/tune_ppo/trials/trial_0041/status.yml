state: interrupted
run_id: 7d923a7527e3445194311b2a29c1c5b6
timesteps: 168960
files:
  model.zip: d6451292904a3c7d0e3dd69a72d3617b33c8273da01183a1ac42a52686069feb
  vecnormalize.pkl: 693736ac5552e077ae5122d2fc41929f3674c6252cab30f398ca9ce3a626197f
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
  args.yml: 8162edea1af699af63e8ecbead61b34edaee189f2fa41f161674e3a7578ddaa5
  hyperparams.yml: e52fde5212ea3dd048e30c32c305d41f7fb872cb2e67696dd477d0e51756f4b1
