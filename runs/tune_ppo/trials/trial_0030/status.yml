state: training
run_id: 4fd81b70da16407d9a1ddca3fcd9378a
timesteps: 348160
files:
  best_model.zip: 4ff0b5b598aa081d35d9e506a591265966597a27e34a6862ac7d019581abd85b
  best_vecnormalize.pkl: 9436c33eaeefb503b05d5502d1fa02aebb0e60a865f22300c8d173ddcff7a034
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
  args.yml: c0819b3ee755a234dcf9a875e12ce7f9bbcd56eed15cc94981eb2228dd72561b
  hyperparams.yml: a1e20a55c837cd07c96d59b894a38783da2005be0bb3a1e3380f763ae0f49df7
checkpoint:
  path: checkpoints/000000348160
  timesteps: 348160
  sha256: 4a91539d72d27b521fdc0adc49044f26ab1c627b78e27454ac3ed3b43c33986d
