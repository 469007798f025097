state: training
run_id: 5e296c35d7054c49b405830c0fe735cf
timesteps: 378880
files:
  best_model.zip: deb14773b87e69533c19f2e0882ff54855ff1a45879c01ce267b685a2ccb65cf
  best_vecnormalize.pkl: 04955ab38ff4b2fc92e85bd3753a9e0830905ee6f8f9477262be3c9e4d426b24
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
  args.yml: 667d6df078933f9613b608121af664fe00b763809c28d13506157c9a5cfecae8
  hyperparams.yml: 7240e69332d6b8b7d6bc9d6274b225ee64eaed688dd35932e565d807c9f40174
checkpoint:
  path: checkpoints/000000378880
  timesteps: 378880
  sha256: 1800cb3817821da63001aae2d20bf7aff73cadadf2b05ed934812d2f61b293cd
