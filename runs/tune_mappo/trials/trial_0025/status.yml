state: training
run_id: a2b74919e29d4f668b74d64a24e655b2
timesteps: 768000
files:
  best_policy.pt: b30f017441b5dce6dd56134f4e80ed146fefc4e56e1be7f656c73348b76910ac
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
pid: 15513
host: vm
records:
  config.yml: 3b5512093b9ca485e6eb53b9d83d221ecd207a3fef46cd9a21309e4cf40139ed
  args.yml: 43dbce53af738fb615b0e1a1e0be5b41e4aa21896e0240d2f57c2adc895d8579
  hyperparams.yml: fdfd7e3af0c815d4155c358dbf37908dead17570c432f20269d387863a45dfcf
checkpoint:
  path: checkpoints/000000768000
  timesteps: 768000
  sha256: cb3fd0aed9456993361dc20a3247eda2073cf9297ae07da3347adbb668353ba3
