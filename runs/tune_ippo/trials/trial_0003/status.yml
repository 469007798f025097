state: complete
run_id: 317a9b4902c54a1593386fa35174d588
timesteps: 2048000
files:
  best_policy.pt: 05e3f2fd46023fd179f97f00f957b9f13fd2114f8987a896f5d0ca88ccb39558
  policy.pt: 8f37ee807175d6e42173aa68dc6576f8780e46e8366adb7d197ab7f7b1496119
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
pid: 24399
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 05cbce7982a15f1e2decc6b821489e423edda5aaa387020ed35f28b1674b5e69
  hyperparams.yml: 6a860a26184327393ee9533d64c556289253b3e3578534332e0f980f4afab409
