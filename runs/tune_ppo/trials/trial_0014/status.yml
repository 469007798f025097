state: complete
run_id: 41af7fc529ee45598eb57859448d98c6
timesteps: 2001920
files:
  best_model.zip: d6f2fe0255ab8ad5442b45696424bdd6b65f5ea5ed154b67a02ee696661f8314
  best_vecnormalize.pkl: 17fe8a4fa22d4d812b5fcb273cf31d650cdabbbb48f79fc33bf1ca0a041ec4b9
  model.zip: c755ce457717480578b654ef5d41691bd3e38c3ce43b8d47cee818d217c71d72
  vecnormalize.pkl: 6084ebba22b8578eaf76afb13bde68fb3718e25d3c35283c4ee12fe7ffb6d3f3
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
pid: 4406
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: b3c4655c76eb0878cfa4b5274d5297d3f77e136007c2ae3904cfaa98107dc5c8
  hyperparams.yml: 86188490979ffa8757b2bb497523da9c3b2306efe1bfbb47492f9e74c485bd45
