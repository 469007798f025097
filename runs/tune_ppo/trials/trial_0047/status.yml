state: training
run_id: 8ec499eac2c543f7a26bd7924b544177
timesteps: 281600
files:
  best_model.zip: 047a8775f48ab93a93974d2629bda4d176f74a8aaa079b39a765036645e69b65
  best_vecnormalize.pkl: dce4cf80ef969d99ade5d355b8f556561c5928cd1c08a4ceaeddbc33dd2f1f93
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
  args.yml: 795167dd509a82ec76e201ecef58ad371cf82e7601915f9bee6c5b0dc2b3ba07
  hyperparams.yml: a3c1ec27580bd5ecaa8c6f5f9a2b5dfac51d72939ae64f7e9048cba5ed1c416b
checkpoint:
  path: checkpoints/000000281600
  timesteps: 281600
  sha256: f20c8c84caf6896931ed7f67fc661c13f76f4f898491bcaa98325a85926592ea
