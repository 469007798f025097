state: complete
run_id: 1ea22c42973a4cf7ae15be9810c05997
timesteps: 2048000
files:
  best_policy.pt: a9259cc87225facc05dde705c03ccbc91d4eb7d91e6e7927572bc806d750fa13
  policy.pt: a6355063b0141e4631b2ee93d26903232efa20e6e3c9603808fcedfd1dcc3030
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
pid: 24399
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: deaf6c0b720461d982d6fc4b239bfd772d99621a2ea34940f9f97526d04b24fe
  hyperparams.yml: 864ceef16f3a3f8e5fde9ef0037f3730a8ca98206b6a3e213f171e939a76dc3c
