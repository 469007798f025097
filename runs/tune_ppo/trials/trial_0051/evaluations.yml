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
  deviation_m: 0.5062239901794146
  near_miss_events: 2.9
  collisions: 4.2
  distance_travelled_m: 7.533172757920117
  min_separation_m: 0.10839615049809218
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.397651368126123
  near_miss_events: 3.9
  collisions: 2.9
  distance_travelled_m: 12.115096677707388
  min_separation_m: 0.10812255392970238
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 600000
  deviation_m: 0.3000359127115264
  near_miss_events: 4.6
  collisions: 4.2
  distance_travelled_m: 14.981204486634578
  min_separation_m: 0.10768096506266206
  excess_safety_events: 0.0
  excess_distance_m: 1.59441
  best: false
