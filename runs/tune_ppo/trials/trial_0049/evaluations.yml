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
  deviation_m: 0.5997091113080076
  near_miss_events: 2.5
  collisions: 2.0
  distance_travelled_m: 5.487383519536504
  min_separation_m: 0.10874156656780845
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.4748084857637007
  near_miss_events: 1.7
  collisions: 0.6
  distance_travelled_m: 8.89630676595377
  min_separation_m: 0.10884952379143453
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
