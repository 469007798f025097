state: training
run_id: e550212153564da6b0e590f4338869be
timesteps: 337920
files:
  best_model.zip: 3b9198b74723bacec07d0ed09b164aedb6dbae40517384a75fb5d0120f16fe7a
  best_vecnormalize.pkl: ef068a3c140c84fccabed3b8adcc6f50102cef4e14a6973f673e6b595283924d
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
  args.yml: 463a41ebbc9c97951c3725d3da52ec71ba36e9f30730ae486fcf4837c42c8ee0
  hyperparams.yml: c70b4358383df474d8f5b5465e96dd4e84c0cb317b9c7d9f57f89a10ad510e82
checkpoint:
  path: checkpoints/000000337920
  timesteps: 337920
  sha256: 6399743185e3815ecb62e96c918452939b5d722b70eb85645acba3887dd540e1
