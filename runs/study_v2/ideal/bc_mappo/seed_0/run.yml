run: ideal/bc_mappo/seed_0
study: experiments/grids/study_v2.yml
study_sha256: 7f031ba723ac0a062c377006c5bc89194582552eac044b0d506b23bfec5e66f8
command: '/work/venv/bin/python3 -m training.train --backend benchmarl --algo mappo
  --scenario four_nodes_10 --set reward_preset=v2 --timesteps 40960000 --seed 0 --out
  runs/study_v2/.work/ideal/bc_mappo/seed_0 --hp eval.freq_timesteps=1280000 --hp
  eval.episodes=20 --hp eval.seed=2000 --no-progress --bc-steps 5000 --tuned-from
  runs/tune_mappo --hp ''eval.stop_rule={min_improvement: 0.05, min_timesteps: 5120000,
  window_fraction: 0.2}'''
wall_s: 1693.7
host: vm
finished_utc: '2026-12-25T13:17:29Z'
timesteps: 6400000
files:
  args.yml: 06fc9449b702826b1d4683a2323c3e9c2cd5e05bfcbdfeb3063877797af09280
  bc.yml: 7eb6917b30eb3a0b4f00621fb3f7748c89b0761e83aa9f68fca1eb65a72d2e95
  bc_policy.pt: 09d02aef4d9e4228295b211ddcaaadc3d0c3e18a9d5bcea85fb033a5bffa86a1
  best_policy.pt: f7e7dfaa1197a961cf176694df8a874854fd0a131df97018f3fdf997b3b4891f
  command.txt: 8176f43cc0ec1073ecee4f1f2fc986d8ab6d1dae6ebf1cfa61bbdf4c2842bbb9
  config.yml: 4d68ebf38d6509d1a2173ef99a26caa3070c68d1b059aadb8f6837f4934c0c2b
  evaluations.yml: fdf3d1cb73322c5ca67494a89f2e423dd2f8759d5ebc7a523fce9972dc1da60e
  hyperparams.yml: 1a9f152c533c3a729734d7293e9d0817bcec7ef7bba642d9c0186d8592de408a
  policy.pt: 5dd40b656994b9c68a2aded1e7c7faef410173887ef0131d7ea135955a9eb9c5
  policy.yml: 4729600d11646397d6937b2af5c779d2907cd44fcb0deae2998f3be4155014c4
  status.yml: 73c2460b534283a57bf76e5a54364d5a62ca74dcd4530468d72bc57c457d3a99
  timing.yml: 5ae0bf0e2dda4d8dd1e750c321f9565a09e8469b8a010de48f4649df23edc629
