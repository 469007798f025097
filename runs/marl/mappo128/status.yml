state: complete
run_id: e5406319c6c848ed83114c312f8be7b2
timesteps: 3008000
files:
  policy.pt: 42686cbad4518f9d7a10cd3932b8af8b1d511719e5260db7712faacb3540f451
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
