state: training
run_id: 0688d49e3f924af79252e9eb28859141
timesteps: 363520
files:
  best_model.zip: cb58c2809eb583e3abc2b7a556199f228aa2df35ada08e7dd7f992605d436143
  best_vecnormalize.pkl: cc50d513fe5bf837d7b80304dbf199ca6ccfa0dbece49c64be37f781e570d5a2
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
  args.yml: 8ce88bdf6812a177af290241f05b47a62532a442c4c32146daf4bfd93885e626
  hyperparams.yml: 8a02844e970cef7b7719574408e6c94483da74f8c4df519573fdff088b6d5c6b
checkpoint:
  path: checkpoints/000000363520
  timesteps: 363520
  sha256: de636a592c9264f8fde560717d2f330397e53bec4fa0dbfa164cebb173f6fcb7
