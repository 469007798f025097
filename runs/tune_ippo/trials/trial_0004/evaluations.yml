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
  deviation_m: 0.6752122867203345
  near_miss_events: 3.2
  collisions: 2.3
  distance_travelled_m: 11.020743981136352
  min_separation_m: 0.10844026478470804
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.6517925493875949
  near_miss_events: 2.2
  collisions: 1.3
  distance_travelled_m: 10.257385541230368
  min_separation_m: 0.10851953503335349
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.5414627916339204
  near_miss_events: 4.7
  collisions: 2.9
  distance_travelled_m: 12.625944843006662
  min_separation_m: 0.10851931486212657
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 832000
  deviation_m: 0.42434532398216546
  near_miss_events: 4.6
  collisions: 3.0
  distance_travelled_m: 11.636900633861819
  min_separation_m: 0.1078995859160595
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1024000
  deviation_m: 0.3275061121497996
  near_miss_events: 7.0
  collisions: 5.9
  distance_travelled_m: 11.772465573247256
  min_separation_m: 0.10774184077558362
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1216000
  deviation_m: 0.24219334606071588
  near_miss_events: 7.4
  collisions: 9.0
  distance_travelled_m: 11.366325041237705
  min_separation_m: 0.10759004072455072
  excess_safety_events: 0.5
  excess_distance_m: 0.0
  best: false
- timesteps: 1408000
  deviation_m: 0.2061044829866371
  near_miss_events: 8.5
  collisions: 9.2
  distance_travelled_m: 12.197863233934203
  min_separation_m: 0.1070927512720516
  excess_safety_events: 0.7
  excess_distance_m: 0.0
  best: false
- timesteps: 1600000
  deviation_m: 0.19965637429871638
  near_miss_events: 7.4
  collisions: 6.2
  distance_travelled_m: 12.397260211112126
  min_separation_m: 0.10718304092177365
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1856000
  deviation_m: 0.21732609524018978
  near_miss_events: 6.7
  collisions: 7.0
  distance_travelled_m: 13.3550923496846
  min_separation_m: 0.10697595332576786
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 2048000
  deviation_m: 0.23027640699878554
  near_miss_events: 4.4
  collisions: 3.5
  distance_travelled_m: 14.534205819921933
  min_separation_m: 0.10762847583347326
  excess_safety_events: 0.0
  excess_distance_m: 1.147411333
  best: false
