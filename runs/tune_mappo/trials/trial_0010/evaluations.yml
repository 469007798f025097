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
  deviation_m: 0.3007257691614901
  near_miss_events: 18.4
  collisions: 38.2
  distance_travelled_m: 12.817063889072074
  min_separation_m: 0.10662683450997937
  excess_safety_events: 38.5
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.3929120483517566
  near_miss_events: 14.0
  collisions: 22.8
  distance_travelled_m: 14.227941860329256
  min_separation_m: 0.10638653093692675
  excess_safety_events: 18.7
  excess_distance_m: 0.841147374
  best: true
