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
  deviation_m: 0.6011931910838741
  near_miss_events: 1.7
  collisions: 0.2
  distance_travelled_m: 5.15233210677154
  min_separation_m: 0.10896180852565926
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.49800300696928607
  near_miss_events: 4.4
  collisions: 6.5
  distance_travelled_m: 6.79393753342107
  min_separation_m: 0.10832560718546409
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
