state: training
run_id: 1a7d700e1f34464892c7ad8e950ae972
timesteps: 204800
files:
  best_model.zip: cabc1004a81eab30df50d7ad9917abe4776983cacf45a5d2a16e3f4adf677136
  best_vecnormalize.pkl: 6010e918ef626aa0f541488d0e607dcc8cf2da0230c625273e7c3b7fa1aca3e0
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
pid: 21620
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 169fe08dc839d5f26d02303205c028014e7c8936e98f7ab9c3955c759a856fac
  hyperparams.yml: a1e20a55c837cd07c96d59b894a38783da2005be0bb3a1e3380f763ae0f49df7
checkpoint:
  path: checkpoints/000000204800
  timesteps: 204800
  sha256: 58ae7b59f9443c5ca0ba4d1c062dd7583e19fcb383f3697f916a5c35286ebe7a
