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
  deviation_m: 0.6642583852887463
  near_miss_events: 1.5
  collisions: 0.4
  distance_travelled_m: 3.878424475688069
  min_separation_m: 0.10883024528985503
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.46704855081876256
  near_miss_events: 3.8
  collisions: 2.2
  distance_travelled_m: 9.439197034937473
  min_separation_m: 0.10871115381418951
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 600000
  deviation_m: 0.28845652337223593
  near_miss_events: 10.5
  collisions: 9.7
  distance_travelled_m: 11.901733526241689
  min_separation_m: 0.10748852722204426
  excess_safety_events: 2.1
  excess_distance_m: 0.0
  best: false
- timesteps: 800000
  deviation_m: 0.39675421305355163
  near_miss_events: 3.0
  collisions: 2.2
  distance_travelled_m: 12.186839963025221
  min_separation_m: 0.10835248153180517
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1000000
  deviation_m: 0.24968517371293958
  near_miss_events: 4.7
  collisions: 7.3
  distance_travelled_m: 13.75249022888097
  min_separation_m: 0.10757932995206439
  excess_safety_events: 0.0
  excess_distance_m: 0.365695742
  best: false
- timesteps: 1200000
  deviation_m: 0.22049936437863046
  near_miss_events: 5.8
  collisions: 8.3
  distance_travelled_m: 14.090681707966777
  min_separation_m: 0.1053962479062403
  excess_safety_events: 0.0
  excess_distance_m: 0.703887221
  best: false
- timesteps: 1400000
  deviation_m: 0.3293415919095676
  near_miss_events: 3.3
  collisions: 3.6
  distance_travelled_m: 14.962694858269293
  min_separation_m: 0.10730788624000151
  excess_safety_events: 0.0
  excess_distance_m: 1.575900372
  best: false
- timesteps: 1600000
  deviation_m: 0.3278681299494304
  near_miss_events: 3.9
  collisions: 3.5
  distance_travelled_m: 13.555204192454458
  min_separation_m: 0.1073980162125391
  excess_safety_events: 0.0
  excess_distance_m: 0.168409706
  best: false
- timesteps: 1800000
  deviation_m: 0.3299655831039091
  near_miss_events: 3.1
  collisions: 3.3
  distance_travelled_m: 15.757068819712696
  min_separation_m: 0.10476702151671424
  excess_safety_events: 0.0
  excess_distance_m: 2.370274333
  best: false
- timesteps: 2000000
  deviation_m: 0.24934359684999877
  near_miss_events: 4.8
  collisions: 5.5
  distance_travelled_m: 17.30835619867154
  min_separation_m: 0.10635510582874383
  excess_safety_events: 0.0
  excess_distance_m: 3.921561712
  best: false
- timesteps: 2001920
  deviation_m: 0.2429583959039298
  near_miss_events: 5.7
  collisions: 6.9
  distance_travelled_m: 17.059213538401625
  min_separation_m: 0.10591931770418955
  excess_safety_events: 0.0
  excess_distance_m: 3.672419052
  best: false
