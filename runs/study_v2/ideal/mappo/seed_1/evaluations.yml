rule: 'best = lexicographically smallest (excess, distance_excess, deviation_m, near_miss_events),
  excess = max(0, collisions - budget.collisions) + max(0, near_miss_events - budget.near_miss_events),
  distance_excess = max(0, distance_travelled_m - budget.distance_travelled_m), all
  means per episode over the eval seeds; budget = the reference controller on the
  same seeds (distance: 1.2 x its distance travelled)'
budget:
  collisions: 4.25
  near_miss_events: 8.15
  deviation_m: 0.03851226740990564
  distance_travelled_m: 11.65396463218986
  source: potential-field
evaluations:
- timesteps: 1280000
  deviation_m: 0.2652856508120006
  near_miss_events: 7.25
  collisions: 7.7
  distance_travelled_m: 11.712133427137973
  min_separation_m: 0.10749788899677551
  excess_safety_events: 3.45
  excess_distance_m: 0.058168795
  best: true
- timesteps: 2560000
  deviation_m: 0.24619773075375373
  near_miss_events: 5.3
  collisions: 4.7
  distance_travelled_m: 15.195503468739606
  min_separation_m: 0.10593108633473745
  excess_safety_events: 0.45
  excess_distance_m: 3.541538837
  best: true
- timesteps: 3840000
  deviation_m: 0.22150252797893616
  near_miss_events: 6.85
  collisions: 7.15
  distance_travelled_m: 16.773663518366682
  min_separation_m: 0.10595724960734663
  excess_safety_events: 2.9
  excess_distance_m: 5.119698886
  best: false
- timesteps: 5120000
  deviation_m: 0.21425847895990074
  near_miss_events: 7.05
  collisions: 6.7
  distance_travelled_m: 17.980753337246746
  min_separation_m: 0.10558758649099592
  excess_safety_events: 2.45
  excess_distance_m: 6.326788705
  best: false
- timesteps: 6400000
  deviation_m: 0.22596642059056132
  near_miss_events: 4.95
  collisions: 4.75
  distance_travelled_m: 18.668063726125812
  min_separation_m: 0.10586862643051002
  excess_safety_events: 0.5
  excess_distance_m: 7.014099094
  best: false
- timesteps: 7680000
  deviation_m: 0.24543596918663674
  near_miss_events: 4.8
  collisions: 3.6
  distance_travelled_m: 18.875103875734126
  min_separation_m: 0.10605218862384035
  excess_safety_events: 0.0
  excess_distance_m: 7.221139244
  best: true
- timesteps: 8960000
  deviation_m: 0.25255033916119723
  near_miss_events: 4.5
  collisions: 2.8
  distance_travelled_m: 18.738299513705723
  min_separation_m: 0.10671369849071076
  excess_safety_events: 0.0
  excess_distance_m: 7.084334882
  best: true
- timesteps: 10240000
  deviation_m: 0.25279164552948563
  near_miss_events: 2.65
  collisions: 1.1
  distance_travelled_m: 18.25404839118421
  min_separation_m: 0.1065262700557886
  excess_safety_events: 0.0
  excess_distance_m: 6.600083759
  best: true
- timesteps: 11520000
  deviation_m: 0.2630451408280466
  near_miss_events: 3.15
  collisions: 2.85
  distance_travelled_m: 18.89321997187842
  min_separation_m: 0.10432575588778714
  excess_safety_events: 0.0
  excess_distance_m: 7.23925534
  best: false
- timesteps: 12800000
  deviation_m: 0.2736153105710068
  near_miss_events: 3.8
  collisions: 2.55
  distance_travelled_m: 18.847750470772834
  min_separation_m: 0.10559407901352925
  excess_safety_events: 0.0
  excess_distance_m: 7.193785839
  best: false
- timesteps: 14080000
  deviation_m: 0.270515019522173
  near_miss_events: 2.7
  collisions: 1.4
  distance_travelled_m: 19.066162799665946
  min_separation_m: 0.10725819892612756
  excess_safety_events: 0.0
  excess_distance_m: 7.412198167
  best: false
- timesteps: 15360000
  deviation_m: 0.27288005118803427
  near_miss_events: 2.4
  collisions: 1.7
  distance_travelled_m: 18.945495961638052
  min_separation_m: 0.10779214306052837
  excess_safety_events: 0.0
  excess_distance_m: 7.291531329
  best: false
- timesteps: 16640000
  deviation_m: 0.27460833153090924
  near_miss_events: 2.65
  collisions: 2.85
  distance_travelled_m: 18.791398777434544
  min_separation_m: 0.10650523163857176
  excess_safety_events: 0.0
  excess_distance_m: 7.137434145
  best: false
- timesteps: 17920000
  deviation_m: 0.2841954124864806
  near_miss_events: 2.35
  collisions: 1.25
  distance_travelled_m: 18.784787536543014
  min_separation_m: 0.10331541594746343
  excess_safety_events: 0.0
  excess_distance_m: 7.130822904
  best: false
- timesteps: 19200000
  deviation_m: 0.27967296259856145
  near_miss_events: 3.4
  collisions: 3.0
  distance_travelled_m: 18.636474394703292
  min_separation_m: 0.10670946823146274
  excess_safety_events: 0.0
  excess_distance_m: 6.982509763
  best: false
- timesteps: 20480000
  deviation_m: 0.2758122679219651
  near_miss_events: 3.05
  collisions: 2.65
  distance_travelled_m: 19.04639683608747
  min_separation_m: 0.10531325630740143
  excess_safety_events: 0.0
  excess_distance_m: 7.392432204
  best: false
