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
  deviation_m: 0.9822436012792315
  near_miss_events: 2.6
  collisions: 3.1
  distance_travelled_m: 7.271723967738062
  min_separation_m: 0.10858842183206692
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.9109030875179316
  near_miss_events: 2.6
  collisions: 1.5
  distance_travelled_m: 5.943817220576693
  min_separation_m: 0.10863833808927656
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 1.0470025992719498
  near_miss_events: 2.5
  collisions: 1.4
  distance_travelled_m: 7.121304702943978
  min_separation_m: 0.10838305591837635
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 832000
  deviation_m: 0.9817397507043122
  near_miss_events: 1.2
  collisions: 1.0
  distance_travelled_m: 3.296022022234993
  min_separation_m: 0.10885059345423205
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1024000
  deviation_m: 0.9287491255405769
  near_miss_events: 1.4
  collisions: 1.6
  distance_travelled_m: 2.7767942680788904
  min_separation_m: 0.10892636042486724
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1216000
  deviation_m: 0.8596968447327914
  near_miss_events: 1.1
  collisions: 0.4
  distance_travelled_m: 2.2013107617912877
  min_separation_m: 0.10888617863416565
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1408000
  deviation_m: 0.7797569967283008
  near_miss_events: 1.4
  collisions: 1.6
  distance_travelled_m: 2.5265839295557706
  min_separation_m: 0.1089362701440394
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1600000
  deviation_m: 0.7312286771316601
  near_miss_events: 2.8
  collisions: 4.0
  distance_travelled_m: 2.9491540404426133
  min_separation_m: 0.10883392755768684
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1856000
  deviation_m: 0.7294615581285615
  near_miss_events: 2.4
  collisions: 2.2
  distance_travelled_m: 3.2681083947808296
  min_separation_m: 0.10894777675434462
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 2048000
  deviation_m: 0.7486683371291375
  near_miss_events: 1.6
  collisions: 0.7
  distance_travelled_m: 4.159299830122523
  min_separation_m: 0.10859559630175461
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
