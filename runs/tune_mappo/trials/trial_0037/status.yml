state: training
run_id: 7c76a94986b54a81bc6e278e5bbc4d38
timesteps: 0
files:
  best_policy.pt: 61034cfb94bc21ea6cb6a5bfea6fd34a9348080955be22481353a376a176b00b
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
pid: 22362
host: vm
records:
  config.yml: 3b5512093b9ca485e6eb53b9d83d221ecd207a3fef46cd9a21309e4cf40139ed
  args.yml: 2ee56111fab479794b53be4bb98eae3e71e5e64b457a19a19d262f0fb4249822
  hyperparams.yml: dded53cd363ed435fe844810e97241b61957c24ce7ad1669efa155422a770263
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: 304214151efb88ecd1c028c11f861eac757601033a7cca80f7a2b22cbaa311e1
