state: complete
run_id: 15a95b23bef24b7b9e94685ebab8bc5d
timesteps: 2048000
files:
  best_policy.pt: 7df5136b5cec17fa55107e4bee91af0fc130d35037e8b3b88ecda4917018978e
  policy.pt: 3e294022bc55e8dd46b64904981da8011c3da8384af4c72f26d2df07a157f5a7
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
pid: 20963
host: vm
records:
  config.yml: c8272f0eac6d72fc1475dd3462cbdbb336eb4d40da0b4babae99ec5109e5a4eb
  args.yml: 27be984b30bc660f917484de3cf1541b22819567c9fc3e0a10471de64cb3b921
  hyperparams.yml: cc951d9b27f6b0f1501cbda1bb27cb7b257cd42079fab954485bbf2d642df60f
