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
  deviation_m: 0.634166273848215
  near_miss_events: 1.9
  collisions: 0.9
  distance_travelled_m: 4.8862782253340615
  min_separation_m: 0.10872430871737336
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.5106145605924194
  near_miss_events: 3.2
  collisions: 1.4
  distance_travelled_m: 7.045722093775671
  min_separation_m: 0.10836443950492826
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.45402296987854546
  near_miss_events: 4.3
  collisions: 3.1
  distance_travelled_m: 7.481610243834335
  min_separation_m: 0.10853076039605242
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 832000
  deviation_m: 0.4436420029473929
  near_miss_events: 3.3
  collisions: 3.0
  distance_travelled_m: 8.168207033895776
  min_separation_m: 0.10826221694408134
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1024000
  deviation_m: 0.38964766434643927
  near_miss_events: 6.0
  collisions: 4.3
  distance_travelled_m: 8.957313548083977
  min_separation_m: 0.10817203832091656
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1216000
  deviation_m: 0.3894708803135645
  near_miss_events: 5.0
  collisions: 4.2
  distance_travelled_m: 9.450007897903685
  min_separation_m: 0.10843719872001091
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1408000
  deviation_m: 0.38055536098982046
  near_miss_events: 6.0
  collisions: 4.8
  distance_travelled_m: 9.576375707536197
  min_separation_m: 0.10835072633760735
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1600000
  deviation_m: 0.4539964311067283
  near_miss_events: 4.5
  collisions: 4.3
  distance_travelled_m: 9.822345541902843
  min_separation_m: 0.1082151400837514
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1856000
  deviation_m: 0.4323379632538081
  near_miss_events: 5.2
  collisions: 4.5
  distance_travelled_m: 10.014975205720956
  min_separation_m: 0.10695893454271556
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 2048000
  deviation_m: 0.46414208499057635
  near_miss_events: 3.3
  collisions: 3.5
  distance_travelled_m: 10.541471705071046
  min_separation_m: 0.1079640652383216
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
