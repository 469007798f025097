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
  deviation_m: 0.3682835765529466
  near_miss_events: 15.4
  collisions: 26.1
  distance_travelled_m: 7.970487321486443
  min_separation_m: 0.10818139761032779
  excess_safety_events: 23.4
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.5255436676687045
  near_miss_events: 2.4
  collisions: 1.2
  distance_travelled_m: 6.840626340234342
  min_separation_m: 0.10852817683974589
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
