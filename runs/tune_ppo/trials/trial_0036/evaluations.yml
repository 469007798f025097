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
  deviation_m: 0.609548367234013
  near_miss_events: 3.2
  collisions: 2.8
  distance_travelled_m: 4.944839323901536
  min_separation_m: 0.1087336197358048
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.514038418619809
  near_miss_events: 2.1
  collisions: 2.1
  distance_travelled_m: 7.653347117606361
  min_separation_m: 0.1082648296990658
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
