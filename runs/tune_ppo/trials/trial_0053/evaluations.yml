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
  deviation_m: 0.3909266109604417
  near_miss_events: 3.7
  collisions: 5.7
  distance_travelled_m: 11.283667998042171
  min_separation_m: 0.106701875047086
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.34508781846887854
  near_miss_events: 5.1
  collisions: 7.6
  distance_travelled_m: 15.789618380234103
  min_separation_m: 0.1047164672528543
  excess_safety_events: 0.0
  excess_distance_m: 2.402823894
  best: false
- timesteps: 600000
  deviation_m: 0.31026954584383815
  near_miss_events: 4.9
  collisions: 7.0
  distance_travelled_m: 19.192465169823034
  min_separation_m: 0.1058143509580406
  excess_safety_events: 0.0
  excess_distance_m: 5.805670683
  best: false
- timesteps: 800000
  deviation_m: 0.2156449949012178
  near_miss_events: 6.3
  collisions: 10.2
  distance_travelled_m: 20.038175071335527
  min_separation_m: 0.10500569044504847
  excess_safety_events: 1.7
  excess_distance_m: 6.651380585
  best: false
