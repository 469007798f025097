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
  deviation_m: 0.5107513263370924
  near_miss_events: 3.3
  collisions: 3.2
  distance_travelled_m: 7.241277677107746
  min_separation_m: 0.10834277141855966
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.3934724847039312
  near_miss_events: 14.9
  collisions: 38.0
  distance_travelled_m: 9.942451549924723
  min_separation_m: 0.10750176843507143
  excess_safety_events: 34.8
  excess_distance_m: 0.0
  best: false
