rule: 'best = lexicographically smallest (excess, distance_excess, deviation_m, near_miss_events),
  excess = max(0, collisions - budget.collisions) + max(0, near_miss_events - budget.near_miss_events),
  distance_excess = max(0, distance_travelled_m - budget.distance_travelled_m), all
  means per episode over the eval seeds; budget = the reference controller on the
  same seeds (distance: 1.2 x its distance travelled)'
budget:
  four_nodes_10:10:
    collisions: 4.366666666666666
    near_miss_events: 8.566666666666666
    deviation_m: 0.03326572565826997
    distance_travelled_m: 11.846219224346171
    source: potential-field
  square_10:10:
    collisions: 3.2666666666666666
    near_miss_events: 5.366666666666666
    deviation_m: 0.028265330056238176
    distance_travelled_m: 14.598700423207458
    source: potential-field
  four_nodes_10:20:
    collisions: 1.0
    near_miss_events: 3.566666666666667
    deviation_m: 0.07645186506081668
    distance_travelled_m: 18.822436075927154
    source: potential-field
evaluations:
- timesteps: 200000
  deviation_m: 0.050340906642075856
  near_miss_events: 5.633333333333333
  collisions: 3.6
  distance_travelled_m: 13.302381609641628
  min_separation_m: 0.10717091839502539
  excess_safety_events: 2.166666666
  excess_distance_m: 0.0
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04567416372650121
      near_miss_events: 8.433333333333334
      collisions: 6.1
      distance_travelled_m: 10.844551647295216
      min_separation_m: 0.10717091839502539
      excess_safety_events: 1.733333333
      excess_distance_m: 0.0
    square_10:10:
      deviation_m: 0.0316338597387773
      near_miss_events: 5.066666666666666
      collisions: 3.2666666666666666
      distance_travelled_m: 12.507970930649822
      min_separation_m: 0.10789083978145915
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.07371469646094907
      near_miss_events: 3.4
      collisions: 1.4333333333333333
      distance_travelled_m: 16.554622250979847
      min_separation_m: 0.10837848723462519
      excess_safety_events: 0.433333333
      excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.04891680873423504
  near_miss_events: 5.6000000000000005
  collisions: 3.022222222222222
  distance_travelled_m: 13.335578896135004
  min_separation_m: 0.1072008015589545
  excess_safety_events: 1.0
  excess_distance_m: 0.0
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04048376370126021
      near_miss_events: 7.966666666666667
      collisions: 4.533333333333333
      distance_travelled_m: 10.795343903971975
      min_separation_m: 0.1072008015589545
      excess_safety_events: 0.166666667
      excess_distance_m: 0.0
    square_10:10:
      deviation_m: 0.028965101609818363
      near_miss_events: 5.9
      collisions: 3.566666666666667
      distance_travelled_m: 12.632882382853039
      min_separation_m: 0.10744679109177768
      excess_safety_events: 0.833333333
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.07730156089162656
      near_miss_events: 2.933333333333333
      collisions: 0.9666666666666667
      distance_travelled_m: 16.578510401579994
      min_separation_m: 0.10853471111812549
      excess_safety_events: 0.0
      excess_distance_m: 0.0
  best: true
- timesteps: 600000
  deviation_m: 0.05190812827402108
  near_miss_events: 5.288888888888889
  collisions: 2.744444444444444
  distance_travelled_m: 13.50148145409203
  min_separation_m: 0.10787221717257144
  excess_safety_events: 0.133333333
  excess_distance_m: 0.0
  per_config:
    four_nodes_10:10:
      deviation_m: 0.05089339192625349
      near_miss_events: 8.033333333333333
      collisions: 4.233333333333333
      distance_travelled_m: 11.0069963858951
      min_separation_m: 0.10814385766706705
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    square_10:10:
      deviation_m: 0.028445271046299587
      near_miss_events: 5.333333333333333
      collisions: 3.4
      distance_travelled_m: 12.689268153798146
      min_separation_m: 0.10787221717257144
      excess_safety_events: 0.133333333
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.07638572184951019
      near_miss_events: 2.5
      collisions: 0.6
      distance_travelled_m: 16.80817982258284
      min_separation_m: 0.10817340914141244
      excess_safety_events: 0.0
      excess_distance_m: 0.0
  best: true
- timesteps: 800000
  deviation_m: 0.04873027452796904
  near_miss_events: 5.033333333333333
  collisions: 2.711111111111111
  distance_travelled_m: 13.462172718155278
  min_separation_m: 0.10702442755796825
  excess_safety_events: 0.133333333
  excess_distance_m: 0.0
  per_config:
    four_nodes_10:10:
      deviation_m: 0.046626335713502706
      near_miss_events: 7.8
      collisions: 4.5
      distance_travelled_m: 10.97195316532833
      min_separation_m: 0.10783698265321347
      excess_safety_events: 0.133333333
      excess_distance_m: 0.0
    square_10:10:
      deviation_m: 0.025463495651695794
      near_miss_events: 4.666666666666667
      collisions: 3.1
      distance_travelled_m: 12.712942050989318
      min_separation_m: 0.10702442755796825
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.07410099221870863
      near_miss_events: 2.6333333333333333
      collisions: 0.5333333333333333
      distance_travelled_m: 16.70162293814818
      min_separation_m: 0.1084136347368506
      excess_safety_events: 0.0
      excess_distance_m: 0.0
  best: true
- timesteps: 1000000
  deviation_m: 0.050221157815453464
  near_miss_events: 5.377777777777777
  collisions: 3.377777777777778
  distance_travelled_m: 13.493045907629154
  min_separation_m: 0.10648228564625645
  excess_safety_events: 1.733333334
  excess_distance_m: 0.0
  per_config:
    four_nodes_10:10:
      deviation_m: 0.046885128148027456
      near_miss_events: 8.266666666666667
      collisions: 6.033333333333333
      distance_travelled_m: 10.991265268031617
      min_separation_m: 0.10648228564625645
      excess_safety_events: 1.666666667
      excess_distance_m: 0.0
    square_10:10:
      deviation_m: 0.02803186267724195
      near_miss_events: 5.3
      collisions: 3.3333333333333335
      distance_travelled_m: 12.656202109383985
      min_separation_m: 0.1074657184809195
      excess_safety_events: 0.066666667
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.07574648262109097
      near_miss_events: 2.566666666666667
      collisions: 0.7666666666666667
      distance_travelled_m: 16.831670345471863
      min_separation_m: 0.10853775559373276
      excess_safety_events: 0.0
      excess_distance_m: 0.0
  best: false
- timesteps: 1004800
  deviation_m: 0.05123330639794927
  near_miss_events: 5.300000000000001
  collisions: 3.5333333333333337
  distance_travelled_m: 13.46705663426841
  min_separation_m: 0.107095705039933
  excess_safety_events: 2.166666667
  excess_distance_m: 0.0
  per_config:
    four_nodes_10:10:
      deviation_m: 0.05264848422143353
      near_miss_events: 7.666666666666667
      collisions: 6.033333333333333
      distance_travelled_m: 11.058781226688728
      min_separation_m: 0.107095705039933
      excess_safety_events: 1.666666667
      excess_distance_m: 0.0
    square_10:10:
      deviation_m: 0.026581302058254225
      near_miss_events: 5.433333333333334
      collisions: 3.7
      distance_travelled_m: 12.695663143649364
      min_separation_m: 0.10740638771691174
      excess_safety_events: 0.5
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.07447013291416006
      near_miss_events: 2.8
      collisions: 0.8666666666666667
      distance_travelled_m: 16.646725532467137
      min_separation_m: 0.1080041847024224
      excess_safety_events: 0.0
      excess_distance_m: 0.0
  best: false
