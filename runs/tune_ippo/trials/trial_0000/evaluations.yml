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
  deviation_m: 0.3836425459827031
  near_miss_events: 5.9
  collisions: 8.9
  distance_travelled_m: 10.23299758579873
  min_separation_m: 0.10839949998870217
  excess_safety_events: 0.4
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.3316246519484731
  near_miss_events: 6.8
  collisions: 12.7
  distance_travelled_m: 13.72981807621018
  min_separation_m: 0.1069082139296243
  excess_safety_events: 4.2
  excess_distance_m: 0.34302359
  best: false
- timesteps: 640000
  deviation_m: 0.3536759873767617
  near_miss_events: 7.4
  collisions: 11.1
  distance_travelled_m: 15.673538356752186
  min_separation_m: 0.10602221071881193
  excess_safety_events: 2.6
  excess_distance_m: 2.28674387
  best: false
- timesteps: 832000
  deviation_m: 0.373685219915113
  near_miss_events: 9.5
  collisions: 15.8
  distance_travelled_m: 17.025642007206468
  min_separation_m: 0.10658723515811289
  excess_safety_events: 7.3
  excess_distance_m: 3.638847521
  best: false
- timesteps: 1024000
  deviation_m: 0.31557768878251685
  near_miss_events: 9.7
  collisions: 14.4
  distance_travelled_m: 17.135750659718354
  min_separation_m: 0.10693308556653677
  excess_safety_events: 6.0
  excess_distance_m: 3.748956173
  best: false
- timesteps: 1216000
  deviation_m: 0.3000338040504425
  near_miss_events: 7.5
  collisions: 8.7
  distance_travelled_m: 16.701562669758847
  min_separation_m: 0.1070854036501775
  excess_safety_events: 0.2
  excess_distance_m: 3.314768183
  best: true
- timesteps: 1408000
  deviation_m: 0.25960902970045396
  near_miss_events: 6.8
  collisions: 9.7
  distance_travelled_m: 16.95088563356369
  min_separation_m: 0.10384936211228649
  excess_safety_events: 1.2
  excess_distance_m: 3.564091147
  best: false
- timesteps: 1600000
  deviation_m: 0.28499288306508447
  near_miss_events: 8.8
  collisions: 11.5
  distance_travelled_m: 17.075959548592984
  min_separation_m: 0.10581293310584927
  excess_safety_events: 3.0
  excess_distance_m: 3.689165062
  best: false
- timesteps: 1856000
  deviation_m: 0.2818962810346915
  near_miss_events: 6.3
  collisions: 5.9
  distance_travelled_m: 17.039191330816497
  min_separation_m: 0.10604418804593782
  excess_safety_events: 0.0
  excess_distance_m: 3.652396844
  best: true
- timesteps: 2048000
  deviation_m: 0.26508392430975725
  near_miss_events: 6.5
  collisions: 8.4
  distance_travelled_m: 16.717553703095593
  min_separation_m: 0.10533922838636871
  excess_safety_events: 0.0
  excess_distance_m: 3.330759216
  best: true
