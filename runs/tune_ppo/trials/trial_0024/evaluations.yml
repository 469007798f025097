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
  deviation_m: 0.573420319495859
  near_miss_events: 3.4
  collisions: 4.8
  distance_travelled_m: 7.248747457740981
  min_separation_m: 0.10832256980106632
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.4896280882555482
  near_miss_events: 2.3
  collisions: 0.8
  distance_travelled_m: 9.96856126968984
  min_separation_m: 0.10780405553534672
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
