state: training
run_id: e8246ea785e04e4a80583b3438f7c808
timesteps: 389120
files:
  best_model.zip: 7b40711b679c0f3f50208d957c0c59633b022b7e1f82ff47c24946e8de4fc8f7
  best_vecnormalize.pkl: f9061a07a390c42b7068f50c549f520d0f71d49ef48f3e1df402149aeb486046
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
  args.yml: e9229a0a0766236b81950227bf92b8438fe5001cae9ca12f25f8a8185293eceb
  hyperparams.yml: 075573606ed8b6d3543977c6a40a56d56680e9100e117bd90d5a875f875a4f7b
checkpoint:
  path: checkpoints/000000389120
  timesteps: 389120
  sha256: 21b91e8fb280ed316d57fb41667a2f86e503989fc239e987be15e53bc22873c9
