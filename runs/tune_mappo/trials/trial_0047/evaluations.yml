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
  deviation_m: 0.43638499884308846
  near_miss_events: 2.9
  collisions: 1.3
  distance_travelled_m: 8.33894387905228
  min_separation_m: 0.10884192963614332
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.33367903020046075
  near_miss_events: 6.4
  collisions: 10.2
  distance_travelled_m: 10.2388595459727
  min_separation_m: 0.10809402625678406
  excess_safety_events: 1.7
  excess_distance_m: 0.0
  best: false
- timesteps: 640000
  deviation_m: 0.4002178730017044
  near_miss_events: 3.2
  collisions: 2.1
  distance_travelled_m: 11.351197372844725
  min_separation_m: 0.10756002816998034
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 832000
  deviation_m: 0.3370813480517093
  near_miss_events: 4.0
  collisions: 4.8
  distance_travelled_m: 13.789995971958689
  min_separation_m: 0.10543094791538578
  excess_safety_events: 0.0
  excess_distance_m: 0.403201485
  best: false
