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
  deviation_m: 0.5135482261297628
  near_miss_events: 4.1
  collisions: 2.4
  distance_travelled_m: 5.686265293125186
  min_separation_m: 0.10868749740813026
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.4652840077766317
  near_miss_events: 4.9
  collisions: 4.4
  distance_travelled_m: 6.9851660927921015
  min_separation_m: 0.10863040185027698
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.3954603275805152
  near_miss_events: 14.4
  collisions: 26.6
  distance_travelled_m: 8.139012063253476
  min_separation_m: 0.10795814704227209
  excess_safety_events: 22.9
  excess_distance_m: 0.0
  best: false
- timesteps: 832000
  deviation_m: 0.4684860588421369
  near_miss_events: 5.2
  collisions: 3.9
  distance_travelled_m: 7.552145883977159
  min_separation_m: 0.10828457693269651
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
