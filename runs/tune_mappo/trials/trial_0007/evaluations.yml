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
  deviation_m: 0.5506246794035623
  near_miss_events: 3.6
  collisions: 3.7
  distance_travelled_m: 6.187453208470224
  min_separation_m: 0.1082633925902746
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.32999261363785726
  near_miss_events: 18.4
  collisions: 32.9
  distance_travelled_m: 9.544644660809281
  min_separation_m: 0.10751308954385623
  excess_safety_events: 33.2
  excess_distance_m: 0.0
  best: false
