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
  deviation_m: 0.6014208490831173
  near_miss_events: 1.8
  collisions: 1.0
  distance_travelled_m: 4.810085443055531
  min_separation_m: 0.1087447292242433
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.5097399909193936
  near_miss_events: 3.8
  collisions: 2.5
  distance_travelled_m: 6.602340161637843
  min_separation_m: 0.10819472995911078
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
