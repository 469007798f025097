state: training
run_id: 75e66369bd6041c0bf32a4060c39e9ff
timesteps: 256000
files:
  best_policy.pt: e2a1676c63df2ae1380a79b64b3773efd863aacf1ea6c1b472e5fac8513ac64e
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
pid: 5601
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 8673ecac99fad217eb2022f919d693aa68736bfc62015f40808ffbafe0d60b6a
  hyperparams.yml: 5e5e5d5deb852d745e308ebc0fde37e18056692408d286b7d6c2975496f4759e
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: d4f669920b368afdf2bf09ca163b3b46cfa6cfafce59ca8a1a6e05e59986a13b
