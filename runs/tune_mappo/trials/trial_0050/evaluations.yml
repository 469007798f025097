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
  deviation_m: 0.4313695166802381
  near_miss_events: 5.5
  collisions: 5.3
  distance_travelled_m: 9.6869568540499
  min_separation_m: 0.1082522012992871
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.3143507260570835
  near_miss_events: 12.2
  collisions: 15.8
  distance_travelled_m: 12.91671021196488
  min_separation_m: 0.1059579311373978
  excess_safety_events: 9.9
  excess_distance_m: 0.0
  best: false
- timesteps: 640000
  deviation_m: 0.36439858373565165
  near_miss_events: 16.1
  collisions: 38.0
  distance_travelled_m: 13.675584033045123
  min_separation_m: 0.10501422202558841
  excess_safety_events: 36.0
  excess_distance_m: 0.288789546
  best: false
- timesteps: 832000
  deviation_m: 0.4010252821638659
  near_miss_events: 9.8
  collisions: 13.4
  distance_travelled_m: 14.80418645421737
  min_separation_m: 0.10510241823844953
  excess_safety_events: 5.1
  excess_distance_m: 1.417391968
  best: false
