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
  deviation_m: 0.6437409052590672
  near_miss_events: 2.4
  collisions: 2.1
  distance_travelled_m: 4.6693619883571325
  min_separation_m: 0.1088514290370117
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.5028268958684647
  near_miss_events: 1.6
  collisions: 0.6
  distance_travelled_m: 7.570276697791426
  min_separation_m: 0.10853086474641466
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
