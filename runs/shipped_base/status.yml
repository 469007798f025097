state: complete
run_id: 15ebd08fad6e4a60ad012f5f8a6a9f1a
timesteps: 3001600
files:
  best_model.zip: a9bb4ff2bfa48eaf795380ba61ba6c669acafec620076f21a5af3c0f9ea720b5
  best_vecnormalize.pkl: 2cd837864811e076b5b60e4b05a3a5e63a11c0735fb63b93c54a4f960ebcb49e
  model.zip: 857167e2be6d7fc266192656bb4c652e46eceddd83cd92c7e24921c3483eb37d
  vecnormalize.pkl: 0bc58c548ba12cfa5b0a924dda2cdde3dec7965056f625c5648d75221beab20f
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
