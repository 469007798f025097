rule: best = lexicographically smallest (excess, deviation_m, near_miss_events), excess
  = max(0, collisions - budget.collisions) + max(0, near_miss_events - budget.near_miss_events),
  all means per episode over the eval seeds; budget = the reference controller on
  the same seeds
budget:
  collisions: 3.0
  near_miss_events: 6.6
  deviation_m: 0.1075074993300859
  source: potential-field
evaluations:
- timesteps: 200000
  deviation_m: 0.11900478874743632
  near_miss_events: 6.6
  collisions: 3.4
  distance_travelled_m: 13.471034204230756
  min_separation_m: 0.10794256687569989
  excess_safety_events: 0.3999999999999999
  best: true
- timesteps: 400000
  deviation_m: 0.1392623331102632
  near_miss_events: 6.0
  collisions: 3.0
  distance_travelled_m: 13.751551646057639
  min_separation_m: 0.10786411611172911
  excess_safety_events: 0.0
  best: true
- timesteps: 600000
  deviation_m: 0.13975855359323625
  near_miss_events: 5.2
  collisions: 1.6
  distance_travelled_m: 13.86646671336473
  min_separation_m: 0.1087244074951173
  excess_safety_events: 0.0
  best: false
- timesteps: 800000
  deviation_m: 0.1713525852275725
  near_miss_events: 5.6
  collisions: 2.4
  distance_travelled_m: 13.521884567828057
  min_separation_m: 0.10842042146063798
  excess_safety_events: 0.0
  best: false
- timesteps: 1000000
  deviation_m: 0.13883759445374408
  near_miss_events: 3.4
  collisions: 0.8
  distance_travelled_m: 13.51807619537982
  min_separation_m: 0.10865608102308975
  excess_safety_events: 0.0
  best: true
- timesteps: 1200000
  deviation_m: 0.12149669183184197
  near_miss_events: 5.0
  collisions: 3.0
  distance_travelled_m: 13.372957237900073
  min_separation_m: 0.10824071679185639
  excess_safety_events: 0.0
  best: true
- timesteps: 1400000
  deviation_m: 0.16873260444914817
  near_miss_events: 4.6
  collisions: 1.4
  distance_travelled_m: 13.125106044179862
  min_separation_m: 0.10838524245085272
  excess_safety_events: 0.0
  best: false
- timesteps: 1600000
  deviation_m: 0.18221341877986288
  near_miss_events: 3.8
  collisions: 1.0
  distance_travelled_m: 12.550494533995806
  min_separation_m: 0.10861772743625535
  excess_safety_events: 0.0
  best: false
- timesteps: 1800000
  deviation_m: 0.13761264233932446
  near_miss_events: 5.6
  collisions: 0.8
  distance_travelled_m: 13.903999656319689
  min_separation_m: 0.10886713916727757
  excess_safety_events: 0.0
  best: false
- timesteps: 2000000
  deviation_m: 0.16665061195358413
  near_miss_events: 5.0
  collisions: 1.4
  distance_travelled_m: 13.875748149145684
  min_separation_m: 0.10893384716802464
  excess_safety_events: 0.0
  best: false
- timesteps: 2200000
  deviation_m: 0.16212192289967015
  near_miss_events: 4.4
  collisions: 2.0
  distance_travelled_m: 13.746974830040335
  min_separation_m: 0.1080668977516498
  excess_safety_events: 0.0
  best: false
- timesteps: 2400000
  deviation_m: 0.115458782579547
  near_miss_events: 5.4
  collisions: 0.4
  distance_travelled_m: 14.727362187372595
  min_separation_m: 0.10852337479208367
  excess_safety_events: 0.0
  best: true
- timesteps: 2600000
  deviation_m: 0.10475032786895
  near_miss_events: 6.0
  collisions: 3.0
  distance_travelled_m: 14.735712858717005
  min_separation_m: 0.10878737101987074
  excess_safety_events: 0.0
  best: true
- timesteps: 2800000
  deviation_m: 0.14854148248861593
  near_miss_events: 4.8
  collisions: 1.6
  distance_travelled_m: 14.392895594115569
  min_separation_m: 0.10836312805045135
  excess_safety_events: 0.0
  best: false
- timesteps: 3000000
  deviation_m: 0.13059989622870694
  near_miss_events: 5.0
  collisions: 3.0
  distance_travelled_m: 14.210292121744597
  min_separation_m: 0.10810133952078466
  excess_safety_events: 0.0
  best: false
- timesteps: 3000320
  deviation_m: 0.1255651494950098
  near_miss_events: 5.8
  collisions: 1.8
  distance_travelled_m: 14.324149612362408
  min_separation_m: 0.10873281184412675
  excess_safety_events: 0.0
  best: false
