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
  deviation_m: 0.7090042481383354
  near_miss_events: 1.7
  collisions: 1.0
  distance_travelled_m: 4.916869961578696
  min_separation_m: 0.10872042322024948
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.5979283361835226
  near_miss_events: 4.6
  collisions: 4.6
  distance_travelled_m: 5.813911683867661
  min_separation_m: 0.108398040582169
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
