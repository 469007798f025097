state: complete
run_id: ed92a7a621794fe8b0e593b364400191
timesteps: 20480000
files:
  best_policy.pt: 889ef1df6c937d9995381ed8a6ff6e859c0c2dcb1517cc885f778885a9a8cc57
  policy.pt: e9bfc5b11581a3e63b5bdcc103bd5559cca5c5de9af22d60a6950d4784551e75
resumes:
- at_timesteps: 3712000
  seed: 471973168
  exact: false
  command: 'swarm-train --backend benchmarl --algo mappo --scenario four_nodes_10
    --set reward_preset=v2 --timesteps 40960000 --seed 1 --out runs/study_v2/.work/ideal/mappo/seed_1
    --hp eval.freq_timesteps=1280000 --hp eval.episodes=20 --hp eval.seed=2000 --no-progress
    --tuned-from runs/tune_mappo --hp ''eval.stop_rule={min_improvement: 0.05, min_timesteps:
    20480000, window_fraction: 0.2}'' --resume'
- at_timesteps: 9856000
  seed: 674480773
  exact: false
  command: 'swarm-train --backend benchmarl --algo mappo --scenario four_nodes_10
    --set reward_preset=v2 --timesteps 40960000 --seed 1 --out runs/study_v2/.work/ideal/mappo/seed_1
    --hp eval.freq_timesteps=1280000 --hp eval.episodes=20 --hp eval.seed=2000 --no-progress
    --tuned-from runs/tune_mappo --hp ''eval.stop_rule={min_improvement: 0.05, min_timesteps:
    20480000, window_fraction: 0.2}'' --resume'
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
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 65075ec500b2b5909df1ac53c3a19b158cf174ce871a662fd81c02c29b5749af
  hyperparams.yml: 8811ecd39dd750e52ce5d56a82c44571eb3c0f97409cbad239213265920dc77a
pid: 9756
host: vm
stop:
  reason: stop_rule
  at_timesteps: 20480000
  window_from_timesteps: 16384000.0
  best_deviation_m_at_window_start: 0.21425847895990074
  best_deviation_m: 0.21425847895990074
  improvement: 0.0
  rule:
    min_timesteps: 20480000
    window_fraction: 0.2
    min_improvement: 0.05
