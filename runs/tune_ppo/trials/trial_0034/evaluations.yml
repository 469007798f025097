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
  deviation_m: 0.5497017686029186
  near_miss_events: 2.3
  collisions: 0.9
  distance_travelled_m: 6.6175249356995876
  min_separation_m: 0.1082033106863973
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.5224132838710601
  near_miss_events: 2.9
  collisions: 1.9
  distance_travelled_m: 8.946388909623895
  min_separation_m: 0.10859203469387566
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
