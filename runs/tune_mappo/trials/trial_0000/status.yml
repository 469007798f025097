state: complete
run_id: a5c0d3b7b8884630bb0bc0f826cde01f
timesteps: 2048000
files:
  best_policy.pt: 0b02ea5d6e44f13f103bd7ba1ff4ccc5db86acc98fa3e7690950e74787626bf6
  policy.pt: ab2308f6520828f4f3bb5295289c9367dcafd94c802b26e921b12661c367e69d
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
pid: 24850
host: vm
records:
  config.yml: c8272f0eac6d72fc1475dd3462cbdbb336eb4d40da0b4babae99ec5109e5a4eb
  args.yml: 042e40d92ad7d01f950ec9e29d7c9685eabb76a20cec551d8b3a53b771171900
  hyperparams.yml: 579496fbe8d45c23442d1300633293da7266cdb39e6d7f52dd11f362915bfc0a
