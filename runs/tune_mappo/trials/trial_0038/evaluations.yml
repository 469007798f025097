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
  deviation_m: 0.4977637854063839
  near_miss_events: 3.9
  collisions: 2.2
  distance_travelled_m: 7.8656631969010675
  min_separation_m: 0.10840263896717733
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.6034773506635995
  near_miss_events: 2.7
  collisions: 2.4
  distance_travelled_m: 7.809494026680166
  min_separation_m: 0.10817298946516304
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 640000
  deviation_m: 0.41095965444181043
  near_miss_events: 4.6
  collisions: 4.7
  distance_travelled_m: 9.809996922628677
  min_separation_m: 0.10839862630253011
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 832000
  deviation_m: 0.40430375423152387
  near_miss_events: 4.9
  collisions: 7.0
  distance_travelled_m: 11.069649026880807
  min_separation_m: 0.10765083990349701
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
