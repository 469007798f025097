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
  deviation_m: 0.614307051637886
  near_miss_events: 1.7
  collisions: 0.8
  distance_travelled_m: 7.966451203211243
  min_separation_m: 0.10889122240938794
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.5177466244938695
  near_miss_events: 2.6
  collisions: 4.3
  distance_travelled_m: 13.219829088174336
  min_separation_m: 0.10682870968737611
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 600000
  deviation_m: 0.4973025191862998
  near_miss_events: 4.8
  collisions: 5.3
  distance_travelled_m: 17.718965400048116
  min_separation_m: 0.10502990042992985
  excess_safety_events: 0.0
  excess_distance_m: 4.332170913
  best: false
- timesteps: 800000
  deviation_m: 0.48833566482038
  near_miss_events: 6.2
  collisions: 10.3
  distance_travelled_m: 21.10964634633177
  min_separation_m: 0.10628457096659882
  excess_safety_events: 1.8
  excess_distance_m: 7.72285186
  best: false
- timesteps: 1000000
  deviation_m: 0.5049887994810145
  near_miss_events: 4.1
  collisions: 4.7
  distance_travelled_m: 23.251093749638265
  min_separation_m: 0.10742716861216
  excess_safety_events: 0.0
  excess_distance_m: 9.864299263
  best: false
- timesteps: 1200000
  deviation_m: 0.4640025367952322
  near_miss_events: 3.6
  collisions: 5.4
  distance_travelled_m: 25.496398210346136
  min_separation_m: 0.10462359433100242
  excess_safety_events: 0.0
  excess_distance_m: 12.109603724
  best: false
- timesteps: 1400000
  deviation_m: 0.5233228442578785
  near_miss_events: 3.1
  collisions: 3.1
  distance_travelled_m: 25.328935583658904
  min_separation_m: 0.10495569320796956
  excess_safety_events: 0.0
  excess_distance_m: 11.942141097
  best: false
- timesteps: 1600000
  deviation_m: 0.48210955995815385
  near_miss_events: 5.5
  collisions: 7.8
  distance_travelled_m: 26.100786741143104
  min_separation_m: 0.10524579913691814
  excess_safety_events: 0.0
  excess_distance_m: 12.713992255
  best: false
- timesteps: 1800000
  deviation_m: 0.4398285443052791
  near_miss_events: 4.3
  collisions: 6.7
  distance_travelled_m: 26.982985775862254
  min_separation_m: 0.10570558048936625
  excess_safety_events: 0.0
  excess_distance_m: 13.596191289
  best: false
- timesteps: 2000000
  deviation_m: 0.4009620086713642
  near_miss_events: 9.9
  collisions: 15.3
  distance_travelled_m: 26.799223709879232
  min_separation_m: 0.10583814019733509
  excess_safety_events: 7.1
  excess_distance_m: 13.412429223
  best: false
- timesteps: 2007040
  deviation_m: 0.4522929020823282
  near_miss_events: 7.9
  collisions: 12.9
  distance_travelled_m: 26.87572425594081
  min_separation_m: 0.10426192259817305
  excess_safety_events: 4.4
  excess_distance_m: 13.488929769
  best: false
