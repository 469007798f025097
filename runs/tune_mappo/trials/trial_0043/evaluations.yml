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
  deviation_m: 0.6432311775751447
  near_miss_events: 1.4
  collisions: 0.2
  distance_travelled_m: 4.808903558621417
  min_separation_m: 0.10880723384441758
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.5701161943612164
  near_miss_events: 3.7
  collisions: 3.2
  distance_travelled_m: 6.532838910106951
  min_separation_m: 0.10868727672562264
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
