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
  deviation_m: 0.4640601789486577
  near_miss_events: 6.5
  collisions: 9.4
  distance_travelled_m: 7.687927913949366
  min_separation_m: 0.10822123022300799
  excess_safety_events: 0.9
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.3979195603924433
  near_miss_events: 8.2
  collisions: 12.6
  distance_travelled_m: 10.110329656013835
  min_separation_m: 0.10739761708538174
  excess_safety_events: 4.1
  excess_distance_m: 0.0
  best: false
