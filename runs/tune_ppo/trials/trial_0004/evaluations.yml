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
  deviation_m: 0.5832025550143738
  near_miss_events: 2.9
  collisions: 2.6
  distance_travelled_m: 6.282974470967118
  min_separation_m: 0.10859170507706833
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.5011943535782123
  near_miss_events: 3.5
  collisions: 2.5
  distance_travelled_m: 9.133680226997274
  min_separation_m: 0.10820421190638847
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 600000
  deviation_m: 0.3279895417868679
  near_miss_events: 5.6
  collisions: 6.5
  distance_travelled_m: 11.938084598799888
  min_separation_m: 0.10614071186501978
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 800000
  deviation_m: 0.3549203335460217
  near_miss_events: 4.5
  collisions: 3.0
  distance_travelled_m: 13.875459294815846
  min_separation_m: 0.1067935119143745
  excess_safety_events: 0.0
  excess_distance_m: 0.488664808
  best: false
- timesteps: 1000000
  deviation_m: 0.3739147364861733
  near_miss_events: 3.0
  collisions: 1.4
  distance_travelled_m: 14.1198034366023
  min_separation_m: 0.10720181496211725
  excess_safety_events: 0.0
  excess_distance_m: 0.73300895
  best: false
- timesteps: 1200000
  deviation_m: 0.2899537064306406
  near_miss_events: 4.7
  collisions: 4.3
  distance_travelled_m: 16.62939692530762
  min_separation_m: 0.1060715910862001
  excess_safety_events: 0.0
  excess_distance_m: 3.242602439
  best: false
- timesteps: 1400000
  deviation_m: 0.2703210579152554
  near_miss_events: 4.8
  collisions: 4.2
  distance_travelled_m: 17.67470713833029
  min_separation_m: 0.10621557537091957
  excess_safety_events: 0.0
  excess_distance_m: 4.287912652
  best: false
- timesteps: 1600000
  deviation_m: 0.26199556760896714
  near_miss_events: 4.8
  collisions: 4.6
  distance_travelled_m: 20.061812120110037
  min_separation_m: 0.10591656395887286
  excess_safety_events: 0.0
  excess_distance_m: 6.675017633
  best: false
- timesteps: 1800000
  deviation_m: 0.24665355446448242
  near_miss_events: 5.2
  collisions: 3.9
  distance_travelled_m: 18.030557309899898
  min_separation_m: 0.10689270964506381
  excess_safety_events: 0.0
  excess_distance_m: 4.643762823
  best: false
- timesteps: 2000000
  deviation_m: 0.19639804772756111
  near_miss_events: 7.0
  collisions: 6.7
  distance_travelled_m: 19.76270744648529
  min_separation_m: 0.10466623509810884
  excess_safety_events: 0.0
  excess_distance_m: 6.37591296
  best: false
- timesteps: 2001920
  deviation_m: 0.1824630708065885
  near_miss_events: 5.0
  collisions: 4.5
  distance_travelled_m: 19.178308452711132
  min_separation_m: 0.1055513529969543
  excess_safety_events: 0.0
  excess_distance_m: 5.791513966
  best: false
