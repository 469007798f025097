state: complete
run_id: 83b51041c74643d58068f4cfcc1bd842
timesteps: 2001920
files:
  best_model.zip: a4f5e313caaa8581bc094115a610148729537016a343f628b719e0570cedcc42
  best_vecnormalize.pkl: 54bf3b274b7ee16e5c315fa8f194f6d824f14d9357dc0bf8ecb365d96033ae84
  model.zip: 76af9f6517446a6612edad72f12f857b1d34d071ae732eb2f59f5f792e2c4e2e
  vecnormalize.pkl: 4a697e311bcac39c28cdee248936aea3b3ada8f86c6dd54153c5a1229ffbf0ba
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
pid: 21620
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: a18337c4258409c0bc5039302ab91107cf6da42f1d91ea0f145c7058c3ad2a5f
  hyperparams.yml: 26b92d0971b69cbda08f04ad92c3a2d330673b0e9c32e9591852136c26393767
