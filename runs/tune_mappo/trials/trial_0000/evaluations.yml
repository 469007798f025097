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
  deviation_m: 0.48527034477370545
  near_miss_events: 5.0
  collisions: 6.0
  distance_travelled_m: 10.528268558142981
  min_separation_m: 0.10790340190791001
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.43598138292589284
  near_miss_events: 9.3
  collisions: 13.8
  distance_travelled_m: 12.432555970663504
  min_separation_m: 0.10674544264854513
  excess_safety_events: 5.3
  excess_distance_m: 0.0
  best: false
- timesteps: 640000
  deviation_m: 0.3612322308133914
  near_miss_events: 8.5
  collisions: 7.0
  distance_travelled_m: 13.712255509193572
  min_separation_m: 0.10758594549122573
  excess_safety_events: 0.0
  excess_distance_m: 0.325461023
  best: false
- timesteps: 832000
  deviation_m: 0.39768078314780675
  near_miss_events: 4.8
  collisions: 4.4
  distance_travelled_m: 13.289521308979877
  min_separation_m: 0.10699682168437803
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1024000
  deviation_m: 0.262746961168933
  near_miss_events: 12.0
  collisions: 18.3
  distance_travelled_m: 15.060340374726445
  min_separation_m: 0.10612129561749793
  excess_safety_events: 12.2
  excess_distance_m: 1.673545888
  best: false
- timesteps: 1216000
  deviation_m: 0.33041584476899605
  near_miss_events: 10.1
  collisions: 12.1
  distance_travelled_m: 14.425167540018856
  min_separation_m: 0.10632994582134243
  excess_safety_events: 4.1
  excess_distance_m: 1.038373053
  best: false
- timesteps: 1408000
  deviation_m: 0.3264757373980995
  near_miss_events: 6.0
  collisions: 8.2
  distance_travelled_m: 14.44509108927115
  min_separation_m: 0.10601772741918741
  excess_safety_events: 0.0
  excess_distance_m: 1.058296603
  best: false
- timesteps: 1600000
  deviation_m: 0.31009850259352334
  near_miss_events: 6.6
  collisions: 4.8
  distance_travelled_m: 14.297302694652316
  min_separation_m: 0.10759253911374635
  excess_safety_events: 0.0
  excess_distance_m: 0.910508208
  best: false
- timesteps: 1856000
  deviation_m: 0.3406047259682062
  near_miss_events: 5.6
  collisions: 4.9
  distance_travelled_m: 14.061219684532697
  min_separation_m: 0.10724863056153185
  excess_safety_events: 0.0
  excess_distance_m: 0.674425198
  best: false
- timesteps: 2048000
  deviation_m: 0.3015362644616293
  near_miss_events: 4.9
  collisions: 7.9
  distance_travelled_m: 14.787201546221329
  min_separation_m: 0.10701238017904566
  excess_safety_events: 0.0
  excess_distance_m: 1.40040706
  best: false
