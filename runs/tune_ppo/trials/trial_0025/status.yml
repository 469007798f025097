state: training
run_id: 4f7412e9578e46378a272da6217e29b9
timesteps: 373760
files:
  best_model.zip: 020be616ba22fd3c7a2a43460fd6afcf3636de7801b350c4a46b05fd835445ce
  best_vecnormalize.pkl: 4b885cd8d5f91714e8e67c99ff60093bc776c11f741e45a508cd67348941c67f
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
pid: 21096
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 8b043351a99891c4b21efaf71a6b2ef1232ac098c4e62a653b5f14ba82915636
  hyperparams.yml: 614d83f24fa2f5e15583d9b7efce3b5368f1a93414cdc2bbfee113c3823e91fa
checkpoint:
  path: checkpoints/000000373760
  timesteps: 373760
  sha256: 9ef3efffb1b52d334eb8ab9ec3ef2ba8148384edd0c773171be253dfa6158374
