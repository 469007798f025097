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
  deviation_m: 0.6978919551369565
  near_miss_events: 3.2
  collisions: 2.6
  distance_travelled_m: 9.188716755939357
  min_separation_m: 0.10842496364911222
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.5234912085842351
  near_miss_events: 4.7
  collisions: 3.8
  distance_travelled_m: 8.504570016335013
  min_separation_m: 0.1081396305232104
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.4976818119950736
  near_miss_events: 4.7
  collisions: 4.2
  distance_travelled_m: 9.994312364956567
  min_separation_m: 0.10800287057590477
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 832000
  deviation_m: 0.4026124468800913
  near_miss_events: 7.0
  collisions: 4.9
  distance_travelled_m: 10.338305544228987
  min_separation_m: 0.10822133740692372
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1024000
  deviation_m: 0.3709678857563352
  near_miss_events: 7.0
  collisions: 4.9
  distance_travelled_m: 10.24200175462787
  min_separation_m: 0.10815282163132393
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1216000
  deviation_m: 0.3862277014700679
  near_miss_events: 7.4
  collisions: 7.6
  distance_travelled_m: 10.363475977866663
  min_separation_m: 0.10798727686628633
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1408000
  deviation_m: 0.44801856168078735
  near_miss_events: 4.0
  collisions: 2.8
  distance_travelled_m: 10.50414603079228
  min_separation_m: 0.10861393918793744
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1600000
  deviation_m: 0.4642143646336052
  near_miss_events: 5.2
  collisions: 5.2
  distance_travelled_m: 10.144131842167665
  min_separation_m: 0.10802420521972869
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1856000
  deviation_m: 0.4489704271148276
  near_miss_events: 9.8
  collisions: 10.7
  distance_travelled_m: 11.354769242561016
  min_separation_m: 0.10792150584944618
  excess_safety_events: 2.4
  excess_distance_m: 0.0
  best: false
- timesteps: 2048000
  deviation_m: 0.44615984489788146
  near_miss_events: 9.6
  collisions: 13.2
  distance_travelled_m: 11.319133007887535
  min_separation_m: 0.10748284588918816
  excess_safety_events: 4.7
  excess_distance_m: 0.0
  best: false
