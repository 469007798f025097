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
  deviation_m: 0.6149915895865362
  near_miss_events: 2.1
  collisions: 1.2
  distance_travelled_m: 5.3047341667602765
  min_separation_m: 0.10874397004286489
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.4503374794324765
  near_miss_events: 3.6
  collisions: 2.8
  distance_travelled_m: 7.899082776358836
  min_separation_m: 0.1083673523163251
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 600000
  deviation_m: 0.37011316413742457
  near_miss_events: 4.5
  collisions: 3.1
  distance_travelled_m: 9.391771720221431
  min_separation_m: 0.1082933217444835
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 800000
  deviation_m: 0.2604689330062656
  near_miss_events: 5.2
  collisions: 4.9
  distance_travelled_m: 11.500630949918417
  min_separation_m: 0.10754075174916494
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1000000
  deviation_m: 0.27552616501794197
  near_miss_events: 3.7
  collisions: 3.4
  distance_travelled_m: 13.263249353519248
  min_separation_m: 0.10712065028635992
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1200000
  deviation_m: 0.3105516571076705
  near_miss_events: 2.6
  collisions: 2.1
  distance_travelled_m: 14.106493078177527
  min_separation_m: 0.10641808644481697
  excess_safety_events: 0.0
  excess_distance_m: 0.719698592
  best: false
- timesteps: 1400000
  deviation_m: 0.28452415450306767
  near_miss_events: 3.5
  collisions: 3.5
  distance_travelled_m: 14.952278697955716
  min_separation_m: 0.10611544302772248
  excess_safety_events: 0.0
  excess_distance_m: 1.565484211
  best: false
- timesteps: 1600000
  deviation_m: 0.2281445612847496
  near_miss_events: 4.4
  collisions: 5.0
  distance_travelled_m: 14.376124858121765
  min_separation_m: 0.10543249294985743
  excess_safety_events: 0.0
  excess_distance_m: 0.989330371
  best: false
- timesteps: 1800000
  deviation_m: 0.20906235432239467
  near_miss_events: 5.7
  collisions: 5.1
  distance_travelled_m: 15.020373334865221
  min_separation_m: 0.10563527284659419
  excess_safety_events: 0.0
  excess_distance_m: 1.633578848
  best: false
- timesteps: 2000000
  deviation_m: 0.25762805357697577
  near_miss_events: 5.6
  collisions: 4.9
  distance_travelled_m: 15.067407307140996
  min_separation_m: 0.10699581687054652
  excess_safety_events: 0.0
  excess_distance_m: 1.680612821
  best: false
- timesteps: 2001920
  deviation_m: 0.22594969903864914
  near_miss_events: 5.5
  collisions: 3.2
  distance_travelled_m: 15.34417890656313
  min_separation_m: 0.10670275163630695
  excess_safety_events: 0.0
  excess_distance_m: 1.95738442
  best: false
