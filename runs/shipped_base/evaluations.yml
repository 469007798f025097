rule: 'best = lexicographically smallest (excess, distance_excess, deviation_m, near_miss_events),
  excess = max(0, collisions - budget.collisions) + max(0, near_miss_events - budget.near_miss_events),
  distance_excess = max(0, distance_travelled_m - budget.distance_travelled_m), all
  means per episode over the eval seeds; budget = the reference controller on the
  same seeds (distance: 1.2 x its distance travelled)'
budget:
  four_nodes_10:10:
    collisions: 4.2
    near_miss_events: 8.9
    deviation_m: 0.04619267067422918
    distance_travelled_m: 13.11152536134807
    source: potential-field
  square_10:10:
    collisions: 2.8
    near_miss_events: 4.6
    deviation_m: 0.03911799520109631
    distance_travelled_m: 15.152617724427566
    source: potential-field
  four_nodes_10:20:
    collisions: 0.7
    near_miss_events: 3.5
    deviation_m: 0.048596085265396716
    distance_travelled_m: 18.6092968192697
    source: potential-field
evaluations:
- timesteps: 200000
  deviation_m: 0.04824906299966963
  near_miss_events: 5.266666666666667
  collisions: 2.233333333333333
  distance_travelled_m: 14.804104480313503
  min_separation_m: 0.10741320649326334
  excess_safety_events: 0.5
  excess_distance_m: 0.0
  per_config:
    four_nodes_10:10:
      deviation_m: 0.0483440131569618
      near_miss_events: 8.0
      collisions: 3.1
      distance_travelled_m: 12.503953104064635
      min_separation_m: 0.10800614472984674
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    square_10:10:
      deviation_m: 0.04385664206968427
      near_miss_events: 4.2
      collisions: 2.5
      distance_travelled_m: 13.757420589060677
      min_separation_m: 0.10741320649326334
      excess_safety_events: 0.0
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.05254653377236281
      near_miss_events: 3.6
      collisions: 1.1
      distance_travelled_m: 18.15093974781519
      min_separation_m: 0.10829739113577025
      excess_safety_events: 0.5
      excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.05368123636094576
  near_miss_events: 5.533333333333334
  collisions: 3.066666666666667
  distance_travelled_m: 16.00972032806505
  min_separation_m: 0.10767862446288295
  excess_safety_events: 1.6
  excess_distance_m: 1.331487587
  per_config:
    four_nodes_10:10:
      deviation_m: 0.055769866750590626
      near_miss_events: 8.4
      collisions: 5.4
      distance_travelled_m: 13.348130471259648
      min_separation_m: 0.10848345916186984
      excess_safety_events: 1.2
      excess_distance_m: 0.23660511
    square_10:10:
      deviation_m: 0.04767489390748499
      near_miss_events: 4.7
      collisions: 2.9
      distance_travelled_m: 14.976851216527589
      min_separation_m: 0.10767862446288295
      excess_safety_events: 0.2
      excess_distance_m: 0.0
    four_nodes_10:20:
      deviation_m: 0.05759894842476164
      near_miss_events: 3.5
      collisions: 0.9
      distance_travelled_m: 19.704179296407915
      min_separation_m: 0.108700878086324
      excess_safety_events: 0.2
      excess_distance_m: 1.094882477
  best: false
- timesteps: 600000
  deviation_m: 0.052291343612273423
  near_miss_events: 5.033333333333333
  collisions: 2.3666666666666667
  distance_travelled_m: 16.531465848198582
  min_separation_m: 0.10753279974296587
  excess_safety_events: 0.3
  excess_distance_m: 2.720957639
  per_config:
    four_nodes_10:10:
      deviation_m: 0.048585193687736505
      near_miss_events: 7.1
      collisions: 3.5
      distance_travelled_m: 13.837942037756601
      min_separation_m: 0.10753279974296587
      excess_safety_events: 0.0
      excess_distance_m: 0.726416676
    square_10:10:
      deviation_m: 0.04655778516664168
      near_miss_events: 4.4
      collisions: 2.7
      distance_travelled_m: 15.437545690306354
      min_separation_m: 0.1076019060965761
      excess_safety_events: 0.0
      excess_distance_m: 0.284927966
    four_nodes_10:20:
      deviation_m: 0.061731051982442095
      near_miss_events: 3.6
      collisions: 0.9
      distance_travelled_m: 20.3189098165328
      min_separation_m: 0.10858869872000514
      excess_safety_events: 0.3
      excess_distance_m: 1.709612997
  best: true
- timesteps: 800000
  deviation_m: 0.05253815893849275
  near_miss_events: 4.666666666666667
  collisions: 1.7000000000000002
  distance_travelled_m: 16.542309840064174
  min_separation_m: 0.10786237582450776
  excess_safety_events: 0.0
  excess_distance_m: 2.753489616
  per_config:
    four_nodes_10:10:
      deviation_m: 0.051046266113016735
      near_miss_events: 6.7
      collisions: 1.7
      distance_travelled_m: 13.65274324924366
      min_separation_m: 0.10810688900107872
      excess_safety_events: 0.0
      excess_distance_m: 0.541217888
    square_10:10:
      deviation_m: 0.0472427572468183
      near_miss_events: 4.1
      collisions: 2.7
      distance_travelled_m: 15.730180729087703
      min_separation_m: 0.10786237582450776
      excess_safety_events: 0.0
      excess_distance_m: 0.577563005
    four_nodes_10:20:
      deviation_m: 0.059325453455643204
      near_miss_events: 3.2
      collisions: 0.7
      distance_travelled_m: 20.244005541861164
      min_separation_m: 0.10877851990919761
      excess_safety_events: 0.0
      excess_distance_m: 1.634708723
  best: true
- timesteps: 1000000
  deviation_m: 0.0522633367449312
  near_miss_events: 4.933333333333334
  collisions: 2.3
  distance_travelled_m: 16.789697499746485
  min_separation_m: 0.10751509611121056
  excess_safety_events: 0.8
  excess_distance_m: 3.495652594
  per_config:
    four_nodes_10:10:
      deviation_m: 0.05094250361325042
      near_miss_events: 7.4
      collisions: 3.4
      distance_travelled_m: 13.84346285234856
      min_separation_m: 0.10794821662303068
      excess_safety_events: 0.0
      excess_distance_m: 0.731937491
    square_10:10:
      deviation_m: 0.04824719697204714
      near_miss_events: 3.6
      collisions: 2.3
      distance_travelled_m: 16.199922931509125
      min_separation_m: 0.10751509611121056
      excess_safety_events: 0.0
      excess_distance_m: 1.047305207
    four_nodes_10:20:
      deviation_m: 0.05760030964949605
      near_miss_events: 3.8
      collisions: 1.2
      distance_travelled_m: 20.325706715381763
      min_separation_m: 0.10860326409998569
      excess_safety_events: 0.8
      excess_distance_m: 1.716409896
  best: false
- timesteps: 1200000
  deviation_m: 0.04718035933606851
  near_miss_events: 5.066666666666667
  collisions: 2.1333333333333333
  distance_travelled_m: 17.308806845666584
  min_separation_m: 0.10741429849645064
  excess_safety_events: 0.5
  excess_distance_m: 5.052980631
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04012263828740575
      near_miss_events: 6.9
      collisions: 3.1
      distance_travelled_m: 14.21609554248927
      min_separation_m: 0.10741429849645064
      excess_safety_events: 0.0
      excess_distance_m: 1.104570181
    square_10:10:
      deviation_m: 0.04460332622944645
      near_miss_events: 4.4
      collisions: 2.5
      distance_travelled_m: 16.64241226076889
      min_separation_m: 0.10803636365707003
      excess_safety_events: 0.0
      excess_distance_m: 1.489794536
    four_nodes_10:20:
      deviation_m: 0.056815113491353354
      near_miss_events: 3.9
      collisions: 0.8
      distance_travelled_m: 21.0679127337416
      min_separation_m: 0.10781411469061726
      excess_safety_events: 0.5
      excess_distance_m: 2.458615914
  best: false
- timesteps: 1400000
  deviation_m: 0.05099551912909822
  near_miss_events: 5.033333333333334
  collisions: 2.066666666666667
  distance_travelled_m: 17.507842540628875
  min_separation_m: 0.10694056727984745
  excess_safety_events: 0.0
  excess_distance_m: 5.650087717
  per_config:
    four_nodes_10:10:
      deviation_m: 0.042122452941551494
      near_miss_events: 7.4
      collisions: 3.5
      distance_travelled_m: 14.084794407259716
      min_separation_m: 0.10831006400584665
      excess_safety_events: 0.0
      excess_distance_m: 0.973269046
    square_10:10:
      deviation_m: 0.05542156357107035
      near_miss_events: 4.2
      collisions: 2.0
      distance_travelled_m: 17.060332816525126
      min_separation_m: 0.10694056727984745
      excess_safety_events: 0.0
      excess_distance_m: 1.907715092
    four_nodes_10:20:
      deviation_m: 0.055442540874672805
      near_miss_events: 3.5
      collisions: 0.7
      distance_travelled_m: 21.378400398101785
      min_separation_m: 0.10839153973649228
      excess_safety_events: 0.0
      excess_distance_m: 2.769103579
  best: false
- timesteps: 1600000
  deviation_m: 0.04998779435229008
  near_miss_events: 4.566666666666666
  collisions: 1.8333333333333333
  distance_travelled_m: 17.530129599223503
  min_separation_m: 0.10610226292873255
  excess_safety_events: 0.6
  excess_distance_m: 5.716948893
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04829541764364205
      near_miss_events: 6.4
      collisions: 1.8
      distance_travelled_m: 14.228733108075318
      min_separation_m: 0.10807123748742707
      excess_safety_events: 0.0
      excess_distance_m: 1.117207747
    square_10:10:
      deviation_m: 0.04439774354736333
      near_miss_events: 3.8
      collisions: 2.4
      distance_travelled_m: 16.71027307275325
      min_separation_m: 0.10610226292873255
      excess_safety_events: 0.0
      excess_distance_m: 1.557655348
    four_nodes_10:20:
      deviation_m: 0.057270221865864855
      near_miss_events: 3.5
      collisions: 1.3
      distance_travelled_m: 21.651382616841946
      min_separation_m: 0.10873098889391673
      excess_safety_events: 0.6
      excess_distance_m: 3.042085798
  best: false
- timesteps: 1800000
  deviation_m: 0.053584485476901776
  near_miss_events: 4.5
  collisions: 1.866666666666667
  distance_travelled_m: 17.564519299377405
  min_separation_m: 0.10775023174253442
  excess_safety_events: 0.4
  excess_distance_m: 5.820117994
  per_config:
    four_nodes_10:10:
      deviation_m: 0.05076036986212499
      near_miss_events: 6.3
      collisions: 2.8
      distance_travelled_m: 14.26770799103682
      min_separation_m: 0.10775023174253442
      excess_safety_events: 0.0
      excess_distance_m: 1.15618263
    square_10:10:
      deviation_m: 0.04889014070786664
      near_miss_events: 3.3
      collisions: 2.1
      distance_travelled_m: 16.623885322991686
      min_separation_m: 0.10853616402694172
      excess_safety_events: 0.0
      excess_distance_m: 1.471267599
    four_nodes_10:20:
      deviation_m: 0.06110294586071369
      near_miss_events: 3.9
      collisions: 0.7
      distance_travelled_m: 21.801964584103704
      min_separation_m: 0.10838332442720773
      excess_safety_events: 0.4
      excess_distance_m: 3.192667765
  best: false
- timesteps: 2000000
  deviation_m: 0.04870505100263108
  near_miss_events: 5.133333333333334
  collisions: 2.1333333333333333
  distance_travelled_m: 17.144386769790614
  min_separation_m: 0.1075757286859155
  excess_safety_events: 0.4
  excess_distance_m: 4.559720405
  per_config:
    four_nodes_10:10:
      deviation_m: 0.05062681817534372
      near_miss_events: 7.4
      collisions: 2.8
      distance_travelled_m: 13.800048347221594
      min_separation_m: 0.1075757286859155
      excess_safety_events: 0.0
      excess_distance_m: 0.688522986
    square_10:10:
      deviation_m: 0.04002182093335617
      near_miss_events: 4.2
      collisions: 2.8
      distance_travelled_m: 16.191741137943914
      min_separation_m: 0.10840311413459044
      excess_safety_events: 0.0
      excess_distance_m: 1.039123414
    four_nodes_10:20:
      deviation_m: 0.05546651389919334
      near_miss_events: 3.8
      collisions: 0.8
      distance_travelled_m: 21.44137082420633
      min_separation_m: 0.1087173512601062
      excess_safety_events: 0.4
      excess_distance_m: 2.832074005
  best: false
- timesteps: 2200000
  deviation_m: 0.053638486406752506
  near_miss_events: 4.699999999999999
  collisions: 2.033333333333333
  distance_travelled_m: 17.10820145155361
  min_separation_m: 0.10791070478185515
  excess_safety_events: 0.3
  excess_distance_m: 4.451164449
  per_config:
    four_nodes_10:10:
      deviation_m: 0.058141945192508315
      near_miss_events: 7.1
      collisions: 3.3
      distance_travelled_m: 14.140016718598378
      min_separation_m: 0.10824567102248481
      excess_safety_events: 0.0
      excess_distance_m: 1.028491357
    square_10:10:
      deviation_m: 0.04569565626487011
      near_miss_events: 3.3
      collisions: 2.0
      distance_travelled_m: 15.959066151871832
      min_separation_m: 0.10791070478185515
      excess_safety_events: 0.0
      excess_distance_m: 0.806448427
    four_nodes_10:20:
      deviation_m: 0.0570778577628791
      near_miss_events: 3.7
      collisions: 0.8
      distance_travelled_m: 21.22552148419062
      min_separation_m: 0.10889461455524233
      excess_safety_events: 0.3
      excess_distance_m: 2.616224665
  best: false
- timesteps: 2400000
  deviation_m: 0.0497464091440895
  near_miss_events: 4.6000000000000005
  collisions: 1.933333333333333
  distance_travelled_m: 17.192306857108488
  min_separation_m: 0.10805181265753301
  excess_safety_events: 0.4
  excess_distance_m: 4.703480666
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04657176636731112
      near_miss_events: 7.8
      collisions: 2.8
      distance_travelled_m: 14.334787111558347
      min_separation_m: 0.10805181265753301
      excess_safety_events: 0.0
      excess_distance_m: 1.22326175
    square_10:10:
      deviation_m: 0.04202419576575609
      near_miss_events: 2.8
      collisions: 1.9
      distance_travelled_m: 16.10214163459285
      min_separation_m: 0.10855638970430273
      excess_safety_events: 0.0
      excess_distance_m: 0.94952391
    four_nodes_10:20:
      deviation_m: 0.0606432652992013
      near_miss_events: 3.2
      collisions: 1.1
      distance_travelled_m: 21.13999182517427
      min_separation_m: 0.10868481786632855
      excess_safety_events: 0.4
      excess_distance_m: 2.530695006
  best: false
- timesteps: 2600000
  deviation_m: 0.053373624389811726
  near_miss_events: 4.6000000000000005
  collisions: 1.8
  distance_travelled_m: 17.402139382695555
  min_separation_m: 0.10743125882302534
  excess_safety_events: 0.4
  excess_distance_m: 5.332978244
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04890948771980653
      near_miss_events: 6.7
      collisions: 2.3
      distance_travelled_m: 14.37530909223386
      min_separation_m: 0.10743125882302534
      excess_safety_events: 0.0
      excess_distance_m: 1.263783731
    square_10:10:
      deviation_m: 0.047387093697223104
      near_miss_events: 3.9
      collisions: 2.0
      distance_travelled_m: 16.02395328004427
      min_separation_m: 0.10778757507839687
      excess_safety_events: 0.0
      excess_distance_m: 0.871335556
    four_nodes_10:20:
      deviation_m: 0.06382429175240555
      near_miss_events: 3.2
      collisions: 1.1
      distance_travelled_m: 21.807155775808532
      min_separation_m: 0.10831805206253674
      excess_safety_events: 0.4
      excess_distance_m: 3.197858957
  best: false
- timesteps: 2800000
  deviation_m: 0.05456869795911121
  near_miss_events: 4.466666666666666
  collisions: 2.0
  distance_travelled_m: 17.5687878381853
  min_separation_m: 0.10649300077492603
  excess_safety_events: 0.0
  excess_distance_m: 5.832923609
  per_config:
    four_nodes_10:10:
      deviation_m: 0.04759217461662617
      near_miss_events: 7.0
      collisions: 2.9
      distance_travelled_m: 14.50704312907941
      min_separation_m: 0.10794848789536636
      excess_safety_events: 0.0
      excess_distance_m: 1.395517768
    square_10:10:
      deviation_m: 0.04753528299272643
      near_miss_events: 3.1
      collisions: 2.4
      distance_travelled_m: 16.3546958719148
      min_separation_m: 0.10649300077492603
      excess_safety_events: 0.0
      excess_distance_m: 1.202078147
    four_nodes_10:20:
      deviation_m: 0.06857863626798105
      near_miss_events: 3.3
      collisions: 0.7
      distance_travelled_m: 21.844624513561694
      min_separation_m: 0.10875794055226594
      excess_safety_events: 0.0
      excess_distance_m: 3.235327694
  best: false
- timesteps: 3000000
  deviation_m: 0.0548595990380491
  near_miss_events: 4.8
  collisions: 2.733333333333334
  distance_travelled_m: 17.66560255604586
  min_separation_m: 0.10709208506598471
  excess_safety_events: 0.9
  excess_distance_m: 6.123367763
  per_config:
    four_nodes_10:10:
      deviation_m: 0.06438500840791124
      near_miss_events: 7.8
      collisions: 4.5
      distance_travelled_m: 14.511133288505807
      min_separation_m: 0.10709208506598471
      excess_safety_events: 0.3
      excess_distance_m: 1.399607927
    square_10:10:
      deviation_m: 0.037371060775818636
      near_miss_events: 3.2
      collisions: 2.4
      distance_travelled_m: 16.398428301959765
      min_separation_m: 0.10727048953144928
      excess_safety_events: 0.0
      excess_distance_m: 1.245810578
    four_nodes_10:20:
      deviation_m: 0.06282272793041745
      near_miss_events: 3.4
      collisions: 1.3
      distance_travelled_m: 22.087246077672013
      min_separation_m: 0.10759996921261414
      excess_safety_events: 0.6
      excess_distance_m: 3.477949258
  best: false
- timesteps: 3001600
  deviation_m: 0.05111952686364818
  near_miss_events: 5.033333333333333
  collisions: 2.2333333333333334
  distance_travelled_m: 17.52130178406831
  min_separation_m: 0.1044579618155206
  excess_safety_events: 0.1
  excess_distance_m: 5.690465447
  per_config:
    four_nodes_10:10:
      deviation_m: 0.047483436691063696
      near_miss_events: 8.3
      collisions: 3.7
      distance_travelled_m: 14.214607187237354
      min_separation_m: 0.107795536064448
      excess_safety_events: 0.0
      excess_distance_m: 1.103081826
    square_10:10:
      deviation_m: 0.04613070624234406
      near_miss_events: 3.7
      collisions: 2.2
      distance_travelled_m: 16.279161950860615
      min_separation_m: 0.1044579618155206
      excess_safety_events: 0.0
      excess_distance_m: 1.126544226
    four_nodes_10:20:
      deviation_m: 0.05974443765753677
      near_miss_events: 3.1
      collisions: 0.8
      distance_travelled_m: 22.070136214106967
      min_separation_m: 0.10894927054333281
      excess_safety_events: 0.1
      excess_distance_m: 3.460839395
  best: false
