state: training
run_id: f81e3f95ebe347debe80cc5e14fc1a52
timesteps: 348160
files:
  best_model.zip: 518a21dfe87ca9d7e4adef867902c42eff7ea5c89fb0e08231acdbb97fc12642
  best_vecnormalize.pkl: 571e4161cd57f2069db1f312c9a631fefc447f46d3074b42ffe52da26ca1c8c9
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
  args.yml: a6af3d61d805bf5e708c218529ec50d7d8baa54aff8a7ffdffea95faf94bad00
  hyperparams.yml: ca00f1209d6c268bba18f6238386a1e887f591af0c25e8a624b8c58bab8849d3
checkpoint:
  path: checkpoints/000000348160
  timesteps: 348160
  sha256: 0e7ebe02f77aa6618639061fc09de8ddec8658715b227da95be12cbd478764cf
