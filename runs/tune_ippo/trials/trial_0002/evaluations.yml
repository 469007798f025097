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
  deviation_m: 0.6236803221619025
  near_miss_events: 2.8
  collisions: 3.0
  distance_travelled_m: 6.405348127945318
  min_separation_m: 0.1079357534474075
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.5323048493310931
  near_miss_events: 4.6
  collisions: 3.8
  distance_travelled_m: 8.343837867982572
  min_separation_m: 0.10831594695303426
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.45812888045630185
  near_miss_events: 5.2
  collisions: 6.6
  distance_travelled_m: 10.217057388789303
  min_separation_m: 0.10640964271217992
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 832000
  deviation_m: 0.4376691592166389
  near_miss_events: 4.5
  collisions: 5.1
  distance_travelled_m: 11.941261113184982
  min_separation_m: 0.10702001189509708
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1024000
  deviation_m: 0.41191176132537055
  near_miss_events: 2.7
  collisions: 1.9
  distance_travelled_m: 11.575881532860976
  min_separation_m: 0.10827798647797086
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1216000
  deviation_m: 0.3751546260168497
  near_miss_events: 3.4
  collisions: 2.1
  distance_travelled_m: 12.773302731830848
  min_separation_m: 0.10820477218325357
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1408000
  deviation_m: 0.40366411643397015
  near_miss_events: 3.2
  collisions: 1.7
  distance_travelled_m: 12.591710304201577
  min_separation_m: 0.10773321711888026
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1600000
  deviation_m: 0.36343400603346393
  near_miss_events: 3.4
  collisions: 1.9
  distance_travelled_m: 12.984427535393987
  min_separation_m: 0.10714246936522327
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1856000
  deviation_m: 0.3357520750175299
  near_miss_events: 3.1
  collisions: 2.4
  distance_travelled_m: 14.35471084063731
  min_separation_m: 0.10740881086702289
  excess_safety_events: 0.0
  excess_distance_m: 0.967916354
  best: false
- timesteps: 2048000
  deviation_m: 0.3260639919819438
  near_miss_events: 3.2
  collisions: 5.0
  distance_travelled_m: 15.045200639661905
  min_separation_m: 0.10704306415125014
  excess_safety_events: 0.0
  excess_distance_m: 1.658406153
  best: false
