state: complete
run_id: bfd9f23e955144ac9f3a325975a377e2
timesteps: 3008000
files:
  policy.pt: a4c78dd2e931b389847e6d341756e575110912689db9d625cd0a82d054e1e53a
resumes: []
software:
  python: 3.11.7
  machine: x86_64
  swarm-env: 0.1.0
  numpy: 2.4.6
  scipy: 1.17.1
  pymunk: 7.4.0
  gymnasium: 1.2.2
  pettingzoo: 1.28.0
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
