rule: 'best = lexicographically smallest (excess, distance_excess, deviation_m, near_miss_events),
  excess = max(0, collisions - budget.collisions) + max(0, near_miss_events - budget.near_miss_events),
  distance_excess = max(0, distance_travelled_m - budget.distance_travelled_m), all
  means per episode over the eval seeds; budget = the reference controller on the
  same seeds (distance: 1.2 x its distance travelled)'
budget:
  four_nodes_10:10:
    collisions: 4.8
    near_miss_events: 8.7
    deviation_m: 0.039091898937660595
    distance_travelled_m: 11.625594361932356
    source: potential-field
  square_10:10:
    collisions: 3.8
    near_miss_events: 4.9
    deviation_m: 0.03047207006319218
    distance_travelled_m: 15.071142301080927
    source: potential-field
  four_nodes_10:20:
    collisions: 1.3
    near_miss_events: 3.9
    deviation_m: 0.1140477636121671
    distance_travelled_m: 19.33226723492299
    source: potential-field
evaluations:
- timesteps: 200000
  deviation_m: 0.07439476013537996
  near_miss_events: 5.666666666666667
  collisions: 3.0666666666666664
  distance_travelled_m: 15.252121896163212
  min_separation_m: 0.1071160770276457
  excess_safety_events: 0.6
  excess_distance_m: 0.481828995
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04559585365035019
      near_miss_events: 8.6
      collisions: 4.7
      distance_travelled_m: 11.9913727135722
      min_separation_m: 0.1071160770276457
      excess_safety_events: 0.0
      excess_distance_m: 0.365778352
    square_10:10:
      deviation_m: 0.049909220993357734
      near_miss_events: 5.2
      collisions: 2.9
      distance_travelled_m: 14.316675097009028
      min_separation_m: 0.10783640804104372
      excess_safety_events: 0.3
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.12767920576243197
      near_miss_events: 3.2
      collisions: 1.6
      distance_travelled_m: 19.448317877908405
      min_separation_m: 0.1082606093154188
      excess_safety_events: 0.3
      excess_distance_m: 0.116050643
  best: true
- timesteps: 400000
  deviation_m: 0.06985534803822051
  near_miss_events: 5.733333333333333
  collisions: 3.1999999999999997
  distance_travelled_m: 16.041419633085393
  min_separation_m: 0.10738586078388529
  excess_safety_events: 1.5
  excess_distance_m: 2.095255001
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04135141073931911
      near_miss_events: 7.9
      collisions: 5.3
      distance_travelled_m: 12.605094745641741
      min_separation_m: 0.10803272888021828
      excess_safety_events: 0.5
      excess_distance_m: 0.979500384
    square_10:10:
      deviation_m: 0.04234759618731022
      near_miss_events: 5.9
      collisions: 3.7
      distance_travelled_m: 15.369185959211773
      min_separation_m: 0.10738586078388529
      excess_safety_events: 1.0
      excess_distance_m: 0.298043658
    four_nodes_10:20:
      deviation_m: 0.12586703718803222
      near_miss_events: 3.4
      collisions: 0.6
      distance_travelled_m: 20.14997819440266
      min_separation_m: 0.10893842447047984
      excess_safety_events: 0.0
      excess_distance_m: 0.817710959
  best: false
- timesteps: 600000
  deviation_m: 0.06887616700452982
  near_miss_events: 6.300000000000001
  collisions: 3.5999999999999996
  distance_travelled_m: 16.395571932883545
  min_separation_m: 0.10754570334471017
  excess_safety_events: 3.4
  excess_distance_m: 3.157711901
  per_config:
    four_nodes_10:10:
      deviation_m: 0.038800704242459676
      near_miss_events: 8.9
      collisions: 5.6
      distance_travelled_m: 12.9822287814787
      min_separation_m: 0.10801014497304007
      excess_safety_events: 1.0
      excess_distance_m: 1.35663442
    square_10:10:
      deviation_m: 0.04326709868818183
      near_miss_events: 6.2
      collisions: 2.8
      distance_travelled_m: 15.536460833863533
      min_separation_m: 0.10754570334471017
      excess_safety_events: 1.3
      excess_distance_m: 0.465318533
    four_nodes_10:20:
      deviation_m: 0.12456069808294797
      near_miss_events: 3.8
      collisions: 2.4
      distance_travelled_m: 20.668026183308406
      min_separation_m: 0.10830088727997525
      excess_safety_events: 1.1
      excess_distance_m: 1.335758948
  best: false
- timesteps: 800000
  deviation_m: 0.07119839640761179
  near_miss_events: 5.5
  collisions: 3.366666666666666
  distance_travelled_m: 16.548117902202165
  min_separation_m: 0.10689421881400132
  excess_safety_events: 1.3
  excess_distance_m: 3.615349808
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04370832101677484
      near_miss_events: 7.6
      collisions: 5.1
      distance_travelled_m: 13.142344227059905
      min_separation_m: 0.10701506286171307
      excess_safety_events: 0.3
      excess_distance_m: 1.516749865
    square_10:10:
      deviation_m: 0.042426583694038345
      near_miss_events: 5.9
      collisions: 3.8
      distance_travelled_m: 15.240578131264652
      min_separation_m: 0.10689421881400132
      excess_safety_events: 1.0
      excess_distance_m: 0.16943583
    four_nodes_10:20:
      deviation_m: 0.1274602845120222
      near_miss_events: 3.0
      collisions: 1.2
      distance_travelled_m: 21.261431348281942
      min_separation_m: 0.10763872447401503
      excess_safety_events: 0.0
      excess_distance_m: 1.929164113
  best: false
- timesteps: 1000000
  deviation_m: 0.07150335273496236
  near_miss_events: 5.733333333333334
  collisions: 2.8666666666666667
  distance_travelled_m: 16.96699130821531
  min_separation_m: 0.10669407386188938
  excess_safety_events: 1.2
  excess_distance_m: 4.871970027
  per_config:
    four_nodes_10:10:
      deviation_m: 0.05269334257352942
      near_miss_events: 8.3
      collisions: 4.0
      distance_travelled_m: 13.603397265552658
      min_separation_m: 0.10813188088201181
      excess_safety_events: 0.0
      excess_distance_m: 1.977802904
    square_10:10:
      deviation_m: 0.04120611167751249
      near_miss_events: 5.3
      collisions: 2.5
      distance_travelled_m: 15.644698790357685
      min_separation_m: 0.10669407386188938
      excess_safety_events: 0.4
      excess_distance_m: 0.573556489
    four_nodes_10:20:
      deviation_m: 0.12061060395384518
      near_miss_events: 3.6
      collisions: 2.1
      distance_travelled_m: 21.652877868735587
      min_separation_m: 0.10822861357780905
      excess_safety_events: 0.8
      excess_distance_m: 2.320610634
  best: false
- timesteps: 1200000
  deviation_m: 0.06881395497185816
  near_miss_events: 5.833333333333333
  collisions: 3.8666666666666667
  distance_travelled_m: 17.21876834569807
  min_separation_m: 0.10683187744513191
  excess_safety_events: 3.2
  excess_distance_m: 5.62730114
  per_config:
    four_nodes_10:10:
      deviation_m: 0.05062672027391215
      near_miss_events: 7.6
      collisions: 5.3
      distance_travelled_m: 13.45262646071013
      min_separation_m: 0.10775043367665893
      excess_safety_events: 0.5
      excess_distance_m: 1.827032099
    square_10:10:
      deviation_m: 0.035670284355012113
      near_miss_events: 6.4
      collisions: 3.8
      distance_travelled_m: 16.452459345635326
      min_separation_m: 0.10683187744513191
      excess_safety_events: 1.5
      excess_distance_m: 1.381317045
    four_nodes_10:20:
      deviation_m: 0.12014486028665021
      near_miss_events: 3.5
      collisions: 2.5
      distance_travelled_m: 21.751219230748763
      min_separation_m: 0.1082020243290145
      excess_safety_events: 1.2
      excess_distance_m: 2.418951996
  best: false
- timesteps: 1400000
  deviation_m: 0.06772943237427977
  near_miss_events: 5.633333333333334
  collisions: 4.0
  distance_travelled_m: 17.563589040886885
  min_separation_m: 0.10792580232592532
  excess_safety_events: 3.0
  excess_distance_m: 6.661763225
  per_config:
    four_nodes_10:10:
      deviation_m: 0.03671081520555805
      near_miss_events: 7.5
      collisions: 6.5
      distance_travelled_m: 13.181587903553126
      min_separation_m: 0.10815824049756688
      excess_safety_events: 1.7
      excess_distance_m: 1.555993542
    square_10:10:
      deviation_m: 0.050577154536902105
      near_miss_events: 5.8
      collisions: 4.0
      distance_travelled_m: 18.057977370701458
      min_separation_m: 0.10792580232592532
      excess_safety_events: 1.1
      excess_distance_m: 2.98683507
    four_nodes_10:20:
      deviation_m: 0.11590032738037914
      near_miss_events: 3.6
      collisions: 1.5
      distance_travelled_m: 21.451201848406075
      min_separation_m: 0.1081217374180975
      excess_safety_events: 0.2
      excess_distance_m: 2.118934613
  best: false
- timesteps: 1600000
  deviation_m: 0.07084867844908914
  near_miss_events: 5.833333333333333
  collisions: 3.3666666666666667
  distance_travelled_m: 17.20542078976635
  min_separation_m: 0.10747639744838144
  excess_safety_events: 2.4
  excess_distance_m: 5.587258472
  per_config:
    four_nodes_10:10:
      deviation_m: 0.03784941364095336
      near_miss_events: 7.9
      collisions: 5.9
      distance_travelled_m: 13.039354343627352
      min_separation_m: 0.1076449359748434
      excess_safety_events: 1.1
      excess_distance_m: 1.413759982
    square_10:10:
      deviation_m: 0.0541910989446839
      near_miss_events: 6.2
      collisions: 3.3
      distance_travelled_m: 17.424111454092046
      min_separation_m: 0.10747639744838144
      excess_safety_events: 1.3
      excess_distance_m: 2.352969153
    four_nodes_10:20:
      deviation_m: 0.12050552276163015
      near_miss_events: 3.4
      collisions: 0.9
      distance_travelled_m: 21.15279657157965
      min_separation_m: 0.108007598460143
      excess_safety_events: 0.0
      excess_distance_m: 1.820529337
  best: false
- timesteps: 1800000
  deviation_m: 0.06635218681910893
  near_miss_events: 6.166666666666667
  collisions: 2.433333333333333
  distance_travelled_m: 17.47986457731267
  min_separation_m: 0.10690880401670133
  excess_safety_events: 1.7
  excess_distance_m: 6.410589835
  per_config:
    four_nodes_10:10:
      deviation_m: 0.03998384594368638
      near_miss_events: 9.0
      collisions: 4.2
      distance_travelled_m: 13.587127883584463
      min_separation_m: 0.10690880401670133
      excess_safety_events: 0.3
      excess_distance_m: 1.961533522
    square_10:10:
      deviation_m: 0.03905552097140853
      near_miss_events: 6.3
      collisions: 2.4
      distance_travelled_m: 16.766130389907666
      min_separation_m: 0.10715363552141607
      excess_safety_events: 1.4
      excess_distance_m: 1.694988089
    four_nodes_10:20:
      deviation_m: 0.12001719354223186
      near_miss_events: 3.2
      collisions: 0.7
      distance_travelled_m: 22.08633545844589
      min_separation_m: 0.10869748772501596
      excess_safety_events: 0.0
      excess_distance_m: 2.754068224
  best: false
- timesteps: 2000000
  deviation_m: 0.07357879709658881
  near_miss_events: 5.966666666666668
  collisions: 3.766666666666666
  distance_travelled_m: 17.518724493150433
  min_separation_m: 0.10775086122877617
  excess_safety_events: 2.9
  excess_distance_m: 6.527169582
  per_config:
    four_nodes_10:10:
      deviation_m: 0.05742857022730426
      near_miss_events: 8.4
      collisions: 6.1
      distance_travelled_m: 13.69228692680764
      min_separation_m: 0.10803699528312985
      excess_safety_events: 1.3
      excess_distance_m: 2.066692565
    square_10:10:
      deviation_m: 0.040845787388765244
      near_miss_events: 6.4
      collisions: 3.8
      distance_travelled_m: 16.60636414014484
      min_separation_m: 0.10775086122877617
      excess_safety_events: 1.5
      excess_distance_m: 1.535221839
    four_nodes_10:20:
      deviation_m: 0.1224620336736969
      near_miss_events: 3.1
      collisions: 1.4
      distance_travelled_m: 22.257522412498822
      min_separation_m: 0.1083086959630497
      excess_safety_events: 0.1
      excess_distance_m: 2.925255178
  best: false
- timesteps: 2200000
  deviation_m: 0.0698350091518416
  near_miss_events: 5.8
  collisions: 4.166666666666666
  distance_travelled_m: 17.79391137636175
  min_separation_m: 0.10646666230096523
  excess_safety_events: 3.4
  excess_distance_m: 7.352730231
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04605672742144598
      near_miss_events: 8.6
      collisions: 7.6
      distance_travelled_m: 14.104187304152466
      min_separation_m: 0.10733549983758457
      excess_safety_events: 2.8
      excess_distance_m: 2.478592942
    square_10:10:
      deviation_m: 0.04591788291929473
      near_miss_events: 5.5
      collisions: 3.8
      distance_travelled_m: 16.910211467793587
      min_separation_m: 0.10646666230096523
      excess_safety_events: 0.6
      excess_distance_m: 1.839069167
    four_nodes_10:20:
      deviation_m: 0.11753041711478407
      near_miss_events: 3.3
      collisions: 1.1
      distance_travelled_m: 22.36733535713919
      min_separation_m: 0.10868654416916926
      excess_safety_events: 0.0
      excess_distance_m: 3.035068122
  best: false
- timesteps: 2400000
  deviation_m: 0.0728125861285905
  near_miss_events: 6.366666666666666
  collisions: 3.766666666666666
  distance_travelled_m: 18.260728268268988
  min_separation_m: 0.10721521913891448
  excess_safety_events: 3.8
  excess_distance_m: 8.753180907
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04446013334474387
      near_miss_events: 8.7
      collisions: 6.7
      distance_travelled_m: 14.559635620355262
      min_separation_m: 0.10823269470439982
      excess_safety_events: 1.9
      excess_distance_m: 2.934041258
    square_10:10:
      deviation_m: 0.05539435500030839
      near_miss_events: 6.1
      collisions: 3.0
      distance_travelled_m: 17.325958726879502
      min_separation_m: 0.10721521913891448
      excess_safety_events: 1.2
      excess_distance_m: 2.254816426
    four_nodes_10:20:
      deviation_m: 0.11858327004071922
      near_miss_events: 4.3
      collisions: 1.6
      distance_travelled_m: 22.8965904575722
      min_separation_m: 0.10807869319431986
      excess_safety_events: 0.7
      excess_distance_m: 3.564323223
  best: false
- timesteps: 2600000
  deviation_m: 0.064775981944287
  near_miss_events: 6.433333333333334
  collisions: 3.5
  distance_travelled_m: 18.15394472907334
  min_separation_m: 0.10693026657366607
  excess_safety_events: 3.7
  excess_distance_m: 8.432830289
  per_config:
    four_nodes_10:10:
      deviation_m: 0.030769813257765198
      near_miss_events: 9.9
      collisions: 6.2
      distance_travelled_m: 13.988092539578485
      min_separation_m: 0.10753818245942645
      excess_safety_events: 2.6
      excess_distance_m: 2.362498178
    square_10:10:
      deviation_m: 0.045245215910816976
      near_miss_events: 5.5
      collisions: 2.5
      distance_travelled_m: 17.46609897343098
      min_separation_m: 0.10693026657366607
      excess_safety_events: 0.6
      excess_distance_m: 2.394956672
    four_nodes_10:20:
      deviation_m: 0.11831291666427882
      near_miss_events: 3.9
      collisions: 1.8
      distance_travelled_m: 23.007642674210558
      min_separation_m: 0.10819677931102299
      excess_safety_events: 0.5
      excess_distance_m: 3.675375439
  best: false
- timesteps: 2800000
  deviation_m: 0.06946818087474967
  near_miss_events: 6.166666666666667
  collisions: 3.0
  distance_travelled_m: 18.253700258120016
  min_separation_m: 0.10703445039082164
  excess_safety_events: 2.0
  excess_distance_m: 8.732096876
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04058345873974997
      near_miss_events: 8.3
      collisions: 4.4
      distance_travelled_m: 13.922429985398981
      min_separation_m: 0.10816664742180272
      excess_safety_events: 0.0
      excess_distance_m: 2.296835623
    square_10:10:
      deviation_m: 0.044751122764989514
      near_miss_events: 6.3
      collisions: 2.7
      distance_travelled_m: 17.89840785782349
      min_separation_m: 0.10703445039082164
      excess_safety_events: 1.4
      excess_distance_m: 2.827265557
    four_nodes_10:20:
      deviation_m: 0.12306996111950952
      near_miss_events: 3.9
      collisions: 1.9
      distance_travelled_m: 22.940262931137575
      min_separation_m: 0.10774000981258723
      excess_safety_events: 0.6
      excess_distance_m: 3.607995696
  best: false
- timesteps: 3000000
  deviation_m: 0.0689504769079008
  near_miss_events: 5.8999999999999995
  collisions: 3.866666666666667
  distance_travelled_m: 18.240858300741127
  min_separation_m: 0.10578449913072456
  excess_safety_events: 2.9
  excess_distance_m: 8.693571004
  per_config:
    four_nodes_10:10:
      deviation_m: 0.03090782423000526
      near_miss_events: 8.7
      collisions: 6.5
      distance_travelled_m: 14.075377730788077
      min_separation_m: 0.1078794571923382
      excess_safety_events: 1.7
      excess_distance_m: 2.449783369
    square_10:10:
      deviation_m: 0.055352162798483553
      near_miss_events: 5.6
      collisions: 3.3
      distance_travelled_m: 17.535837841190123
      min_separation_m: 0.10578449913072456
      excess_safety_events: 0.7
      excess_distance_m: 2.46469554
    four_nodes_10:20:
      deviation_m: 0.12059144369521362
      near_miss_events: 3.4
      collisions: 1.8
      distance_travelled_m: 23.111359330245186
      min_separation_m: 0.10766299110532093
      excess_safety_events: 0.5
      excess_distance_m: 3.779092095
  best: false
- timesteps: 3001600
  deviation_m: 0.0724524438866153
  near_miss_events: 6.0
  collisions: 4.1000000000000005
  distance_travelled_m: 18.415514294326425
  min_separation_m: 0.1064269152167194
  excess_safety_events: 3.8
  excess_distance_m: 9.217538985
  per_config:
    four_nodes_10:10:
      deviation_m: 0.052367989204165855
      near_miss_events: 8.7
      collisions: 6.7
      distance_travelled_m: 14.512747176423167
      min_separation_m: 0.10691393776056592
      excess_safety_events: 1.9
      excess_distance_m: 2.887152814
    square_10:10:
      deviation_m: 0.041067381406706224
      near_miss_events: 5.6
      collisions: 3.1
      distance_travelled_m: 17.570334934967583
      min_separation_m: 0.1064269152167194
      excess_safety_events: 0.7
      excess_distance_m: 2.499192634
    four_nodes_10:20:
      deviation_m: 0.1239219610489738
      near_miss_events: 3.7
      collisions: 2.5
      distance_travelled_m: 23.163460771588518
      min_separation_m: 0.1085316138447413
      excess_safety_events: 1.2
      excess_distance_m: 3.831193537
  best: false
