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
- timesteps: 200000
  deviation_m: 0.6295621815326118
  near_miss_events: 1.4
  collisions: 0.8
  distance_travelled_m: 6.044351299986721
  min_separation_m: 0.10871757744455658
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.46613973161050104
  near_miss_events: 3.3
  collisions: 3.8
  distance_travelled_m: 10.064519344376787
  min_separation_m: 0.10835196222243727
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
