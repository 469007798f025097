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
  deviation_m: 0.6906833074503935
  near_miss_events: 1.7
  collisions: 0.9
  distance_travelled_m: 4.075962632892953
  min_separation_m: 0.1088618265556153
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.6253722084579848
  near_miss_events: 2.2
  collisions: 1.0
  distance_travelled_m: 5.428771182875565
  min_separation_m: 0.10855200215466114
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
