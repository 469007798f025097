state: complete
run_id: 93585699e1f64abcad24e0f2f1b507de
timesteps: 2048000
files:
  best_policy.pt: ebd1c70ad161a43c8d5a28f71a1498f95d7be2feb3047f0189d5cbd92b85669c
  policy.pt: 8192b6b98b231bedb2f0b30c852a5fe3d35603dd702cfe672672978bad2f739e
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
  args.yml: 7d395e872e928184865b461fcfc4d260615e46e06aef1296268dea1a958b71f1
  hyperparams.yml: d19cb9750b32d568144d16138dd72acf0bee76fb6dab9d0bbd3e5b771636e1ed
