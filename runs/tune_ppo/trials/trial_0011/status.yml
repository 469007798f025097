state: training
run_id: 8ad6533fbceb47deba62d0dd7d0cd6c6
timesteps: 348160
files:
  best_model.zip: 16724c9b0337e5f3d26946f8cc8e794a87a46a1780fb9f1409780738613e1254
  best_vecnormalize.pkl: 9cea27a7951cadab228ba1ed569998f18c58716fba5f9d8d79dafc9582c84df7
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
pid: 22363
host: vm
records:
  config.yml: 3b5512093b9ca485e6eb53b9d83d221ecd207a3fef46cd9a21309e4cf40139ed
  args.yml: aa45fddf489e21f87dc69c43dce43b9d119d7c9f832df6ba58bff0f7c91871ff
  hyperparams.yml: 8243b0670e9128d575f05351d2046c2f8cfb9408eed6316df9304c655b1ba4a5
checkpoint:
  path: checkpoints/000000348160
  timesteps: 348160
  sha256: 81721feec94ec345f5fff1563ef6c965e2502b669bf9f600989b045e1404fb1c
