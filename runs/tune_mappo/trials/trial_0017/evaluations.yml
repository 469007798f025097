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
  deviation_m: 0.6555174657914677
  near_miss_events: 4.3
  collisions: 3.1
  distance_travelled_m: 9.737629471867239
  min_separation_m: 0.10854909936868273
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.47773046850770395
  near_miss_events: 7.5
  collisions: 6.4
  distance_travelled_m: 9.276043787075057
  min_separation_m: 0.10837105267652665
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.5574681151185877
  near_miss_events: 7.0
  collisions: 6.6
  distance_travelled_m: 10.121877986135802
  min_separation_m: 0.10835069240583702
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
