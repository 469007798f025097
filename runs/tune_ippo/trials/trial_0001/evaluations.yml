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
  deviation_m: 0.641764644990523
  near_miss_events: 2.0
  collisions: 1.0
  distance_travelled_m: 5.021111565052424
  min_separation_m: 0.1088592565823759
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.5348616632660517
  near_miss_events: 3.7
  collisions: 4.6
  distance_travelled_m: 6.866017670464393
  min_separation_m: 0.10838516306736354
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.5479143039622015
  near_miss_events: 4.5
  collisions: 3.6
  distance_travelled_m: 6.893731419941725
  min_separation_m: 0.10820986116160376
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 832000
  deviation_m: 0.45349878700812746
  near_miss_events: 3.6
  collisions: 1.8
  distance_travelled_m: 8.335367803614428
  min_separation_m: 0.10872862142717281
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1024000
  deviation_m: 0.40187132345921456
  near_miss_events: 5.0
  collisions: 5.7
  distance_travelled_m: 8.678502042460009
  min_separation_m: 0.10816190992985891
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1216000
  deviation_m: 0.4139818706366924
  near_miss_events: 5.2
  collisions: 5.1
  distance_travelled_m: 9.370315123253018
  min_separation_m: 0.10847792918516563
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1408000
  deviation_m: 0.49573666462237675
  near_miss_events: 3.7
  collisions: 2.5
  distance_travelled_m: 9.244199209349414
  min_separation_m: 0.10858040527773208
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1600000
  deviation_m: 0.5284909283413943
  near_miss_events: 3.1
  collisions: 2.1
  distance_travelled_m: 9.733304219778447
  min_separation_m: 0.10827040476464653
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1856000
  deviation_m: 0.4612361879464878
  near_miss_events: 5.3
  collisions: 4.0
  distance_travelled_m: 10.380542747849839
  min_separation_m: 0.10802547161625398
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 2048000
  deviation_m: 0.441214143294694
  near_miss_events: 4.4
  collisions: 4.6
  distance_travelled_m: 10.814304113934245
  min_separation_m: 0.10695847203880522
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
