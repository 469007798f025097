state: training
run_id: 20c9b84151d34dd58490696c1a27499d
timesteps: 0
files:
  best_policy.pt: d28930835723763d870adde444a32769dd99e597ebed99c64c10805fefc175d1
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
  args.yml: f2f52129915f0dfa589598c00b02410ecc2fa482b04b2f65461a9d9797443d51
  hyperparams.yml: c145ed34b3d0f220c8ab246290ace1f007d6be037465382818f191ddaf0909cb
checkpoint:
  path: checkpoints/000000000000
  timesteps: 0
  sha256: 2f732629858326a453903bef0e07b94a55f6494ce1334a1c64a9a8aacd6938ec
