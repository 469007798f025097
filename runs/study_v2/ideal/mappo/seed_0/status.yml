state: complete
run_id: fe36ae64cabb40af9793b9753aca084d
timesteps: 20480000
files:
  best_policy.pt: 291cf31967261123209852a4c74ce699c15926b62de50d942d5a9fc55fd6369d
  policy.pt: 0f87d059b40ef5c185f96b6d1e4e5011550a20e4d8a896361908fa9bea94157a
resumes:
- at_timesteps: 7104000
  seed: 1388170829
  exact: false
  command: 'swarm-train --backend benchmarl --algo mappo --scenario four_nodes_10
    --set reward_preset=v2 --timesteps 40960000 --seed 0 --out runs/study_v2/.work/ideal/mappo/seed_0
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
pid: 22099
host: vm
records:
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  args.yml: 223834b90780c2c427db9652214284e9acc35c8f96f32423ad0ca9334873f756
  hyperparams.yml: 8811ecd39dd750e52ce5d56a82c44571eb3c0f97409cbad239213265920dc77a
stop:
  reason: stop_rule
  at_timesteps: 20480000
  window_from_timesteps: 16384000.0
  best_deviation_m_at_window_start: 0.2547588992311106
  best_deviation_m: 0.2547588992311106
  improvement: 0.0
  rule:
    min_timesteps: 20480000
    window_fraction: 0.2
    min_improvement: 0.05
