state: training
run_id: 0c9ca2b9c11b4829bbce8fd99f5fec4b
timesteps: 378880
files:
  best_model.zip: af846ed7e6271818867c31ce37295ddf99612283d65b328438be507b49c56290
  best_vecnormalize.pkl: d259ce93c9863c96aefd7af0396dd66726fbb73ab8ff1a8ea39591e0d33fedfd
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
pid: 21096
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 3c7e9d92b0e73add348180fa1755d3347cd9b3c26abdac158f0ba90973a09da9
  hyperparams.yml: c75080d5492d45c1068487679114e95db640f0eefd8b60e31a3e06d8b7ac7a3e
checkpoint:
  path: checkpoints/000000378880
  timesteps: 378880
  sha256: 859c3ebf162a9c983c792f1ec7e95c396d3b5b1c504d63ac6bf34ce71acdecc8
