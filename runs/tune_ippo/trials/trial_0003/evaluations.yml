rule: 'best = lexicographically smallest (excess, distance_excess, deviation_m, near_miss_events),
  excess = max(0, collisions - budget.collisions) + max(0, near_miss_events - budget.near_miss_events),
  distance_excess = max(0, distance_travelled_m - budget.distance_travelled_m), all
  means per episode over the eval seeds; budget = the reference controller on the
  same seeds (distance: 1.2 x its distance travelled)'
budget:
  collisions: 8.5
  near_miss_events: 9.6
  deviation_m: 0.034439097657067874
  distance_travelled_m: 13.386794486629922
  source: potential-field
evaluations:
- timesteps: 256000
  deviation_m: 0.997535784043281
  near_miss_events: 2.6
  collisions: 2.6
  distance_travelled_m: 7.209596354010726
  min_separation_m: 0.10858533079317874
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.8684140386545398
  near_miss_events: 2.3
  collisions: 2.0
  distance_travelled_m: 5.491553527617263
  min_separation_m: 0.1087545277398666
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.9789219004904034
  near_miss_events: 2.7
  collisions: 1.2
  distance_travelled_m: 6.975449009405193
  min_separation_m: 0.1087190721004213
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 832000
  deviation_m: 0.9077564743878046
  near_miss_events: 1.3
  collisions: 0.7
  distance_travelled_m: 3.254865834077255
  min_separation_m: 0.10891248969764451
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1024000
  deviation_m: 0.9186261728371218
  near_miss_events: 1.5
  collisions: 0.9
  distance_travelled_m: 3.2834323926666924
  min_separation_m: 0.10893525607042212
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1216000
  deviation_m: 0.8629978040854736
  near_miss_events: 1.2
  collisions: 0.5
  distance_travelled_m: 2.544315446525689
  min_separation_m: 0.10895585090699669
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1408000
  deviation_m: 0.7797765702439786
  near_miss_events: 1.6
  collisions: 0.9
  distance_travelled_m: 2.8466630701292135
  min_separation_m: 0.10890839101654182
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1600000
  deviation_m: 0.7546668038568826
  near_miss_events: 1.7
  collisions: 1.2
  distance_travelled_m: 3.4539368544608124
  min_separation_m: 0.10874611671392577
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1856000
  deviation_m: 0.8450130810276946
  near_miss_events: 1.1
  collisions: 0.2
  distance_travelled_m: 2.7843128453176114
  min_separation_m: 0.10910785639288732
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 2048000
  deviation_m: 0.8942546936391519
  near_miss_events: 1.1
  collisions: 0.6
  distance_travelled_m: 2.8817892263862213
  min_separation_m: 0.10900189852726229
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
