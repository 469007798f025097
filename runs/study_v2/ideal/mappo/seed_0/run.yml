run: ideal/mappo/seed_0
study: experiments/grids/study_v2.yml
study_sha256: 7f031ba723ac0a062c377006c5bc89194582552eac044b0d506b23bfec5e66f8
command: '/work/venv/bin/python3 -m training.train --backend benchmarl --algo mappo
  --scenario four_nodes_10 --set reward_preset=v2 --timesteps 40960000 --seed 0 --out
  runs/study_v2/.work/ideal/mappo/seed_0 --hp eval.freq_timesteps=1280000 --hp eval.episodes=20
  --hp eval.seed=2000 --no-progress --tuned-from runs/tune_mappo --hp ''eval.stop_rule={min_improvement:
  0.05, min_timesteps: 20480000, window_fraction: 0.2}'' --resume'
wall_s: 5573.6
host: vm
finished_utc: '2026-12-25T12:49:15Z'
timesteps: 20480000
files:
  args.yml: 223834b90780c2c427db9652214284e9acc35c8f96f32423ad0ca9334873f756
  best_policy.pt: 291cf31967261123209852a4c74ce699c15926b62de50d942d5a9fc55fd6369d
  command.txt: a77918305f00966334bb205fe72b7f02d1b696ae22344ca5b4c2c02c63576882
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  evaluations.yml: cfe358c26515e699a68b1cb1755c94ac7ea46ddd714477a782db82fcbc22a54a
  hyperparams.yml: 8811ecd39dd750e52ce5d56a82c44571eb3c0f97409cbad239213265920dc77a
  policy.pt: 0f87d059b40ef5c185f96b6d1e4e5011550a20e4d8a896361908fa9bea94157a
  policy.yml: 4729600d11646397d6937b2af5c779d2907cd44fcb0deae2998f3be4155014c4
  status.yml: 8e70ab127b846a495cc4432f029a79dc748a92e5dbaffdb7ca30772045d21929
  timing.yml: 341fef4477b5d3d19c8dfdaf26e808cf9ed8836f14ff83e81f1607b2014ed053
