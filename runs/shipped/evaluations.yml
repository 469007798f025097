rule: 'best = lexicographically smallest (excess, distance_excess, deviation_m, near_miss_events),
  excess = max(0, collisions - budget.collisions) + max(0, near_miss_events - budget.near_miss_events),
  distance_excess = max(0, distance_travelled_m - budget.distance_travelled_m), all
  means per episode over the eval seeds; budget = the reference controller on the
  same seeds (distance: 1.2 x its distance travelled)'
budget:
  four_nodes_10:10:
    collisions: 3.7333333333333334
    near_miss_events: 8.066666666666666
    deviation_m: 0.03959021559477479
    distance_travelled_m: 12.663883395634857
    source: potential-field
  square_10:10:
    collisions: 2.6666666666666665
    near_miss_events: 4.433333333333334
    deviation_m: 0.03741527935015523
    distance_travelled_m: 14.898955276168927
    source: potential-field
  four_nodes_10:20:
    collisions: 0.6666666666666666
    near_miss_events: 3.3
    deviation_m: 0.06954146121002298
    distance_travelled_m: 18.03653308353737
    source: potential-field
evaluations:
- timesteps: 200000
  deviation_m: 0.04693830990560018
  near_miss_events: 5.1
  collisions: 2.255555555555556
  distance_travelled_m: 13.305884962946187
  min_separation_m: 0.10660494840368577
  excess_safety_events: 0.3
  excess_distance_m: 0.0
  per_config:
    four_nodes_10:10:
      deviation_m: 0.03741756640043053
      near_miss_events: 7.6
      collisions: 3.6333333333333333
      distance_travelled_m: 11.199000043472914
      min_separation_m: 0.1070793587386072
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    square_10:10:
      deviation_m: 0.0356248106190492
      near_miss_events: 4.3
      collisions: 2.2666666666666666
      distance_travelled_m: 13.07286014300197
      min_separation_m: 0.10660494840368577
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.0677725526973208
      near_miss_events: 3.4
      collisions: 0.8666666666666667
      distance_travelled_m: 15.645794702363682
      min_separation_m: 0.10824359085274637
      excess_safety_events: 0.3
      excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.04586980618438937
  near_miss_events: 4.655555555555556
  collisions: 2.577777777777778
  distance_travelled_m: 13.317695396426316
  min_separation_m: 0.1073982769924535
  excess_safety_events: 0.666666667
  excess_distance_m: 0.0
  per_config:
    four_nodes_10:10:
      deviation_m: 0.03862290005560087
      near_miss_events: 6.666666666666667
      collisions: 3.9
      distance_travelled_m: 11.375170744257186
      min_separation_m: 0.1073982769924535
      excess_safety_events: 0.166666667
      excess_distance_m: 0.0
    square_10:10:
      deviation_m: 0.03140638108150082
      near_miss_events: 4.333333333333333
      collisions: 2.6666666666666665
      distance_travelled_m: 12.877584112797662
      min_separation_m: 0.10745341001761562
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.06758013741606642
      near_miss_events: 2.966666666666667
      collisions: 1.1666666666666667
      distance_travelled_m: 15.700331332224101
      min_separation_m: 0.10769968831017439
      excess_safety_events: 0.5
      excess_distance_m: 0.0
  best: false
- timesteps: 600000
  deviation_m: 0.04681774097954396
  near_miss_events: 4.733333333333333
  collisions: 2.466666666666667
  distance_travelled_m: 13.250037199576882
  min_separation_m: 0.10743619041981661
  excess_safety_events: 0.5
  excess_distance_m: 0.0
  per_config:
    four_nodes_10:10:
      deviation_m: 0.03304882936135972
      near_miss_events: 6.533333333333333
      collisions: 3.7333333333333334
      distance_travelled_m: 11.168420187059493
      min_separation_m: 0.10763235146849401
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    square_10:10:
      deviation_m: 0.032853565478219764
      near_miss_events: 4.3
      collisions: 2.566666666666667
      distance_travelled_m: 13.027353595632691
      min_separation_m: 0.10743619041981661
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.07455082809905238
      near_miss_events: 3.3666666666666667
      collisions: 1.1
      distance_travelled_m: 15.55433781603846
      min_separation_m: 0.1074599933924503
      excess_safety_events: 0.5
      excess_distance_m: 0.0
  best: false
- timesteps: 800000
  deviation_m: 0.0504551740655095
  near_miss_events: 4.666666666666667
  collisions: 2.055555555555556
  distance_travelled_m: 13.135614668164566
  min_separation_m: 0.10749008177929084
  excess_safety_events: 0.166666667
  excess_distance_m: 0.0
  per_config:
    four_nodes_10:10:
      deviation_m: 0.044095119156144266
      near_miss_events: 6.7
      collisions: 2.8333333333333335
      distance_travelled_m: 11.022128149618613
      min_separation_m: 0.10811707967889891
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    square_10:10:
      deviation_m: 0.035577418867653456
      near_miss_events: 4.3
      collisions: 2.5
      distance_travelled_m: 12.888651382212078
      min_separation_m: 0.10749008177929084
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.07169298417273076
      near_miss_events: 3.0
      collisions: 0.8333333333333334
      distance_travelled_m: 15.49606447266301
      min_separation_m: 0.10863300873866286
      excess_safety_events: 0.166666667
      excess_distance_m: 0.0
  best: true
- timesteps: 1000000
  deviation_m: 0.05374194045301537
  near_miss_events: 4.533333333333333
  collisions: 2.2666666666666666
  distance_travelled_m: 13.16906985653849
  min_separation_m: 0.10768727738082022
  excess_safety_events: 0.633333333
  excess_distance_m: 0.0
  per_config:
    four_nodes_10:10:
      deviation_m: 0.049136629280670106
      near_miss_events: 6.6
      collisions: 3.2666666666666666
      distance_travelled_m: 11.16368065061648
      min_separation_m: 0.10780000962819435
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    square_10:10:
      deviation_m: 0.03688753028964162
      near_miss_events: 3.9
      collisions: 2.2333333333333334
      distance_travelled_m: 12.74075518148792
      min_separation_m: 0.10768727738082022
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.07520166178873439
      near_miss_events: 3.1
      collisions: 1.3
      distance_travelled_m: 15.602773737511075
      min_separation_m: 0.1084262804680696
      excess_safety_events: 0.633333333
      excess_distance_m: 0.0
  best: false
- timesteps: 1004800
  deviation_m: 0.05197577672995209
  near_miss_events: 4.677777777777778
  collisions: 2.077777777777778
  distance_travelled_m: 13.171376612429592
  min_separation_m: 0.1074622853495673
  excess_safety_events: 0.566666667
  excess_distance_m: 0.0
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04506066206766094
      near_miss_events: 6.9
      collisions: 2.566666666666667
      distance_travelled_m: 11.10653521459917
      min_separation_m: 0.1074622853495673
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    square_10:10:
      deviation_m: 0.03612984010934978
      near_miss_events: 3.966666666666667
      collisions: 2.433333333333333
      distance_travelled_m: 12.771690603828606
      min_separation_m: 0.10792119812627307
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.07473682801284555
      near_miss_events: 3.1666666666666665
      collisions: 1.2333333333333334
      distance_travelled_m: 15.635904018861005
      min_separation_m: 0.10815037140518446
      excess_safety_events: 0.566666667
      excess_distance_m: 0.0
  best: false
