run: ideal/mappo/seed_1
study: experiments/grids/study_v2.yml
study_sha256: 7f031ba723ac0a062c377006c5bc89194582552eac044b0d506b23bfec5e66f8
command: '/work/venv/bin/python3 -m training.train --backend benchmarl --algo mappo
  --scenario four_nodes_10 --set reward_preset=v2 --timesteps 40960000 --seed 1 --out
  runs/study_v2/.work/ideal/mappo/seed_1 --hp eval.freq_timesteps=1280000 --hp eval.episodes=20
  --hp eval.seed=2000 --no-progress --tuned-from runs/tune_mappo --hp ''eval.stop_rule={min_improvement:
  0.05, min_timesteps: 20480000, window_fraction: 0.2}'' --resume'
wall_s: 5212.3
host: vm
finished_utc: '2026-12-25T17:13:33Z'
timesteps: 20480000
parts: 2
carried_wall_s: 952.5
files:
  args.yml: 65075ec500b2b5909df1ac53c3a19b158cf174ce871a662fd81c02c29b5749af
  best_policy.pt: 889ef1df6c937d9995381ed8a6ff6e859c0c2dcb1517cc885f778885a9a8cc57
  carry.yml: f796eb8ed7679e34725d21d2ae80f48f756b53f29bc63f5ead86bfaabe492f3c
  command.txt: b2afd6131b4e108cb4b2ce75d3ee127896120a1315fb22077d130aa936f006db
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  evaluations.yml: 1dbb8c21ce5841804bf7c5d617031b4b031e92bfed15859057cb2324840c22fd
  hyperparams.yml: 8811ecd39dd750e52ce5d56a82c44571eb3c0f97409cbad239213265920dc77a
  policy.pt: e9bfc5b11581a3e63b5bdcc103bd5559cca5c5de9af22d60a6950d4784551e75
  policy.yml: 4729600d11646397d6937b2af5c779d2907cd44fcb0deae2998f3be4155014c4
  status.yml: 47f2e548b2f24f742bca26602afbd1854d6d871412a9f2cf0b5cc6f169d1dbea
  timing.yml: 9a088ae297dec081366cda1b85f9e1965802373f177dfc630a741704981ccce8
