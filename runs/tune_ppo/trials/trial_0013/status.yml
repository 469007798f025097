state: training
run_id: b61c6870cf4a42edbae233da6235f118
timesteps: 337920
files:
  best_model.zip: 94168b0b2312b4a9155bc89f03a1e7650ad7f26f6fb42491b54d70bc1c6dcb58
  best_vecnormalize.pkl: e810d62ddd37e56af3812f7f38ff4ac6bb2541f98b8afc7f779c14a8745a794f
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
pid: 3489
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 33ca2b523b0fb1eda414ac581994b3640312d9b44d89a49c45a535804ca2ff7a
  hyperparams.yml: f810d26dc5b52c0b935f2fa9f32942a5216d1079231ba4c3822fe2931b3ad582
checkpoint:
  path: checkpoints/000000337920
  timesteps: 337920
  sha256: 474586b2babb54d2c909c5b846df5591fc4ed677afaeac9fc68eb24a27504489
