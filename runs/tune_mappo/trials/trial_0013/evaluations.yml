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
  deviation_m: 0.5943262206031396
  near_miss_events: 2.3
  collisions: 1.1
  distance_travelled_m: 5.0052269240418905
  min_separation_m: 0.10891626811668682
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.41962937425412816
  near_miss_events: 6.3
  collisions: 7.7
  distance_travelled_m: 7.620148394762933
  min_separation_m: 0.10805545021511792
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.39316318110232606
  near_miss_events: 4.5
  collisions: 4.6
  distance_travelled_m: 8.44001384442048
  min_separation_m: 0.1084092246241268
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 832000
  deviation_m: 0.3989427725821303
  near_miss_events: 5.9
  collisions: 4.2
  distance_travelled_m: 9.403480972754988
  min_separation_m: 0.10774996725718974
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1024000
  deviation_m: 0.40335306051997916
  near_miss_events: 4.5
  collisions: 3.2
  distance_travelled_m: 9.943939015039993
  min_separation_m: 0.10849590090427239
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1216000
  deviation_m: 0.445296702306939
  near_miss_events: 3.2
  collisions: 3.3
  distance_travelled_m: 10.693375506663841
  min_separation_m: 0.10771295712839991
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1408000
  deviation_m: 0.3869757313830905
  near_miss_events: 5.2
  collisions: 5.4
  distance_travelled_m: 11.387980494166397
  min_separation_m: 0.10686572083591993
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1600000
  deviation_m: 0.3281170382245343
  near_miss_events: 5.6
  collisions: 3.7
  distance_travelled_m: 12.682662134500905
  min_separation_m: 0.1081854335347425
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1856000
  deviation_m: 0.33876199407309315
  near_miss_events: 5.4
  collisions: 5.6
  distance_travelled_m: 13.038766159254854
  min_separation_m: 0.108262983977109
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 2048000
  deviation_m: 0.32357011491858495
  near_miss_events: 5.3
  collisions: 3.2
  distance_travelled_m: 13.80094945375879
  min_separation_m: 0.10818323627553421
  excess_safety_events: 0.0
  excess_distance_m: 0.414154967
  best: false
