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
  deviation_m: 0.3927499240501237
  near_miss_events: 7.3
  collisions: 9.5
  distance_travelled_m: 11.669230961023867
  min_separation_m: 0.10779638839571261
  excess_safety_events: 1.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.21911249689603488
  near_miss_events: 10.9
  collisions: 18.4
  distance_travelled_m: 17.061339753565413
  min_separation_m: 0.106591777334624
  excess_safety_events: 11.2
  excess_distance_m: 3.674545267
  best: false
