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
  deviation_m: 0.6311395449172265
  near_miss_events: 1.3
  collisions: 0.9
  distance_travelled_m: 9.67888168825482
  min_separation_m: 0.10872878247860437
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.413313708449759
  near_miss_events: 3.4
  collisions: 4.6
  distance_travelled_m: 14.917800058338605
  min_separation_m: 0.10456754303621843
  excess_safety_events: 0.0
  excess_distance_m: 1.531005572
  best: false
