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
  deviation_m: 0.6925591620184256
  near_miss_events: 3.6
  collisions: 2.5
  distance_travelled_m: 8.067190450461215
  min_separation_m: 0.10838287506391968
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.64282735143014
  near_miss_events: 1.9
  collisions: 1.5
  distance_travelled_m: 6.227166780921578
  min_separation_m: 0.108329160748923
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
