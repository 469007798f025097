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
  deviation_m: 0.4516508365814474
  near_miss_events: 8.1
  collisions: 12.5
  distance_travelled_m: 8.546149559602666
  min_separation_m: 0.10852769438746511
  excess_safety_events: 4.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.4856358757264033
  near_miss_events: 3.7
  collisions: 3.1
  distance_travelled_m: 8.717818675487592
  min_separation_m: 0.10785415564823571
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.40169000951463324
  near_miss_events: 4.9
  collisions: 4.4
  distance_travelled_m: 10.071070523151336
  min_separation_m: 0.10858131667135412
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 832000
  deviation_m: 0.4097724433537534
  near_miss_events: 5.5
  collisions: 5.2
  distance_travelled_m: 11.56749045736259
  min_separation_m: 0.10736746246459433
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
