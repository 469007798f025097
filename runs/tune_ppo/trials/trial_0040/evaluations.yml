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
  deviation_m: 0.5912237111078816
  near_miss_events: 2.2
  collisions: 1.6
  distance_travelled_m: 6.168531912164179
  min_separation_m: 0.10882954192694519
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.5523765212699254
  near_miss_events: 1.7
  collisions: 1.3
  distance_travelled_m: 9.421658763778515
  min_separation_m: 0.10805383694894785
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
