state: interrupted
run_id: 0306871d30174b8da93b5aa0200ef7e5
timesteps: 6277120
files:
  best_model.zip: 2bff1996c280eec5b3ec4921df7ed2f2de8b94353ecaa887974876f80485e490
  best_vecnormalize.pkl: f2d2d4bd9e7e034ec04d00b7a6d5ddec656318a2cf2194542e6ea3a453776258
  model.zip: 13d71d56916081081031b65e6ecaf551bbd6a7a9c60a694ff61304b2045d2886
  vecnormalize.pkl: 0b8f099ea61a20dac2c469743acff889d481761a36e7a6b7bec717ea0e916d74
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
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 85ea69768670a5af1b459cbe16afddaa59773e8047b46be9f20c4b75e52ee7b4
  hyperparams.yml: d7217656c66e19d8d4375010df8625ba2c84174bb9df7819d1b996f5298176b0
