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
  deviation_m: 0.565436481322765
  near_miss_events: 1.5
  collisions: 0.7
  distance_travelled_m: 6.698491965724793
  min_separation_m: 0.1088766601155136
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.4476384380715818
  near_miss_events: 1.8
  collisions: 1.1
  distance_travelled_m: 8.658292011888673
  min_separation_m: 0.10865972360873706
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 600000
  deviation_m: 0.39153549393342213
  near_miss_events: 2.4
  collisions: 1.4
  distance_travelled_m: 10.662998957467142
  min_separation_m: 0.10816639539798245
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 800000
  deviation_m: 0.3551226077915409
  near_miss_events: 3.4
  collisions: 4.4
  distance_travelled_m: 11.944373890130372
  min_separation_m: 0.10742814399924755
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1000000
  deviation_m: 0.3625623609544416
  near_miss_events: 2.6
  collisions: 1.5
  distance_travelled_m: 13.60122763859925
  min_separation_m: 0.10737947931280252
  excess_safety_events: 0.0
  excess_distance_m: 0.214433152
  best: false
- timesteps: 1200000
  deviation_m: 0.3039397538322804
  near_miss_events: 3.5
  collisions: 3.6
  distance_travelled_m: 17.0884320119956
  min_separation_m: 0.10689331789027767
  excess_safety_events: 0.0
  excess_distance_m: 3.701637525
  best: false
- timesteps: 1400000
  deviation_m: 0.2714040276024534
  near_miss_events: 3.9
  collisions: 2.4
  distance_travelled_m: 18.900247238759516
  min_separation_m: 0.10498858344575304
  excess_safety_events: 0.0
  excess_distance_m: 5.513452752
  best: false
- timesteps: 1600000
  deviation_m: 0.24935845971426787
  near_miss_events: 2.9
  collisions: 2.4
  distance_travelled_m: 17.882367359284352
  min_separation_m: 0.10580933077352313
  excess_safety_events: 0.0
  excess_distance_m: 4.495572873
  best: false
- timesteps: 1800000
  deviation_m: 0.23553855313346456
  near_miss_events: 4.5
  collisions: 6.2
  distance_travelled_m: 18.72491792542695
  min_separation_m: 0.10561604809372897
  excess_safety_events: 0.0
  excess_distance_m: 5.338123439
  best: false
- timesteps: 2000000
  deviation_m: 0.2032601487473779
  near_miss_events: 4.6
  collisions: 5.1
  distance_travelled_m: 20.290139590954958
  min_separation_m: 0.10574438806183259
  excess_safety_events: 0.0
  excess_distance_m: 6.903345104
  best: false
- timesteps: 2001920
  deviation_m: 0.19908933929931588
  near_miss_events: 5.1
  collisions: 5.6
  distance_travelled_m: 20.431283923913945
  min_separation_m: 0.1048276628316556
  excess_safety_events: 0.0
  excess_distance_m: 7.044489437
  best: false
