rule: 'best = lexicographically smallest (excess, distance_excess, deviation_m, near_miss_events),
  excess = max(0, collisions - budget.collisions) + max(0, near_miss_events - budget.near_miss_events),
  distance_excess = max(0, distance_travelled_m - budget.distance_travelled_m), all
  means per episode over the eval seeds; budget = the reference controller on the
  same seeds (distance: 1.2 x its distance travelled)'
budget:
  collisions: 4.25
  near_miss_events: 8.15
  deviation_m: 0.03851226740990564
  distance_travelled_m: 11.65396463218986
  source: potential-field
evaluations:
- timesteps: 1280000
  deviation_m: 0.2652856508120006
  near_miss_events: 7.25
  collisions: 7.7
  distance_travelled_m: 11.712133427137973
  min_separation_m: 0.10749788899677551
  excess_safety_events: 3.45
  excess_distance_m: 0.058168795
  best: true
- timesteps: 2560000
  deviation_m: 0.24619773075375373
  near_miss_events: 5.3
  collisions: 4.7
  distance_travelled_m: 15.195503468739606
  min_separation_m: 0.10593108633473745
  excess_safety_events: 0.45
  excess_distance_m: 3.541538837
  best: true
