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
  deviation_m: 0.5862193623188043
  near_miss_events: 2.7
  collisions: 1.3
  distance_travelled_m: 5.300782878792933
  min_separation_m: 0.10889455941966021
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.4576207575174755
  near_miss_events: 4.2
  collisions: 3.7
  distance_travelled_m: 7.463005657338651
  min_separation_m: 0.10813105874092216
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.49520609771420193
  near_miss_events: 3.5
  collisions: 2.4
  distance_travelled_m: 7.351072927528622
  min_separation_m: 0.10863166849393985
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 832000
  deviation_m: 0.5233885350370273
  near_miss_events: 2.8
  collisions: 1.6
  distance_travelled_m: 8.235193397804954
  min_separation_m: 0.10871802105388295
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
