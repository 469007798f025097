state: training
run_id: 6b90763a3c7b48eabc380207fe0a0542
timesteps: 307200
files:
  best_model.zip: 2fec34c43e7e404487249b8653aeaea07bbed13974c83a03d01f25eee854b4f6
  best_vecnormalize.pkl: aa8bac3cfa70befdb69a1a17f7be72330fb4fa35b0a8e7179b62308d4f93e3cc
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
  args.yml: 6690b62ba886f799daba43e489a35e0abd0ae72bbe91ca0b3146b0351ac65141
  hyperparams.yml: ed221536809d7ca9ad426bfb1b5c999749952e5a8f5a48d09f79ef6ea99303f8
checkpoint:
  path: checkpoints/000000307200
  timesteps: 307200
  sha256: 2a28d1e020ce43227467dbb3ac098fd0664cd764b1dc75553d850a68daf90aa4
