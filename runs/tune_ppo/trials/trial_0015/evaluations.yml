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
  deviation_m: 0.6852923089618452
  near_miss_events: 1.5
  collisions: 0.5
  distance_travelled_m: 5.6584256370449655
  min_separation_m: 0.10897226685486035
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.6126097509549664
  near_miss_events: 1.6
  collisions: 0.7
  distance_travelled_m: 9.28758431512265
  min_separation_m: 0.10836979316977871
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
