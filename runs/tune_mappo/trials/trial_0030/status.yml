state: training
run_id: 6c03554ab0af4b57af0bf293098d655a
timesteps: 256000
files:
  best_policy.pt: 63cab9e743a8fa617a6773a35389c0c47f8fb65a50b908d65698de6bfd182806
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
  args.yml: 919e8b93f0014bc5a972596fede89f17333bcdb174cdfe4cebddb982a5786c60
  hyperparams.yml: 67355010f00c4238cc9040e31d7d009d8bcbab713ad2567e045dbf2b75d6e72b
checkpoint:
  path: checkpoints/000000256000
  timesteps: 256000
  sha256: b1d12a7fee0e15dc74319bdb3f16291a4c5ea5185b5915e95ae06287d1e39d08
