rule: 'best = lexicographically smallest (excess, distance_excess, deviation_m, near_miss_events),
  excess = max(0, collisions - budget.collisions) + max(0, near_miss_events - budget.near_miss_events),
  distance_excess = max(0, distance_travelled_m - budget.distance_travelled_m), all
  means per episode over the eval seeds; budget = the reference controller on the
  same seeds (distance: 1.2 x its distance travelled)'
budget:
  collisions: 4.8
  near_miss_events: 8.7
  deviation_m: 0.039091898937660595
  distance_travelled_m: 11.625594361932356
  source: potential-field
evaluations:
- timesteps: 192000
  deviation_m: 0.039657664753013806
  near_miss_events: 9.2
  collisions: 6.9
  distance_travelled_m: 11.211228161722618
  min_separation_m: 0.10640703328539973
  excess_safety_events: 2.6
  excess_distance_m: 0.0
  best: true
- timesteps: 384000
  deviation_m: 0.033886596455674954
  near_miss_events: 7.5
  collisions: 4.9
  distance_travelled_m: 11.539737492265825
  min_separation_m: 0.10789210135150326
  excess_safety_events: 0.1
  excess_distance_m: 0.0
  best: true
- timesteps: 576000
  deviation_m: 0.03519556550568334
  near_miss_events: 8.1
  collisions: 3.1
  distance_travelled_m: 12.132987822939246
  min_separation_m: 0.10819826480053392
  excess_safety_events: 0.0
  excess_distance_m: 0.507393461
  best: true
- timesteps: 768000
  deviation_m: 0.02966054744365416
  near_miss_events: 7.4
  collisions: 4.0
  distance_travelled_m: 13.150404712339085
  min_separation_m: 0.10657321163760172
  excess_safety_events: 0.0
  excess_distance_m: 1.52481035
  best: false
- timesteps: 960000
  deviation_m: 0.04148216647233721
  near_miss_events: 8.7
  collisions: 5.1
  distance_travelled_m: 14.013793658837475
  min_separation_m: 0.10737503523875189
  excess_safety_events: 0.3
  excess_distance_m: 2.388199297
  best: false
- timesteps: 1152000
  deviation_m: 0.034327454235037316
  near_miss_events: 7.8
  collisions: 3.8
  distance_travelled_m: 14.225250593418448
  min_separation_m: 0.10763398837417598
  excess_safety_events: 0.0
  excess_distance_m: 2.599656231
  best: false
- timesteps: 1344000
  deviation_m: 0.0395789007809559
  near_miss_events: 7.8
  collisions: 4.9
  distance_travelled_m: 14.947316656231397
  min_separation_m: 0.10829692677799051
  excess_safety_events: 0.1
  excess_distance_m: 3.321722294
  best: false
- timesteps: 1536000
  deviation_m: 0.032537107070030706
  near_miss_events: 7.9
  collisions: 3.2
  distance_travelled_m: 15.018414145660525
  min_separation_m: 0.10784618633126683
  excess_safety_events: 0.0
  excess_distance_m: 3.392819784
  best: false
- timesteps: 1728000
  deviation_m: 0.043639391762747025
  near_miss_events: 8.7
  collisions: 6.7
  distance_travelled_m: 14.688672556661128
  min_separation_m: 0.1063270303554019
  excess_safety_events: 1.9
  excess_distance_m: 3.063078195
  best: false
- timesteps: 1920000
  deviation_m: 0.02281338090979928
  near_miss_events: 7.9
  collisions: 4.2
  distance_travelled_m: 14.98544108292693
  min_separation_m: 0.10794510714366588
  excess_safety_events: 0.0
  excess_distance_m: 3.359846721
  best: false
