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
  deviation_m: 0.6019715640509959
  near_miss_events: 3.4
  collisions: 3.0
  distance_travelled_m: 9.517227274344702
  min_separation_m: 0.10858323940617344
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.48800004350204185
  near_miss_events: 3.6
  collisions: 2.5
  distance_travelled_m: 9.378958004760054
  min_separation_m: 0.1083051734462615
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.5748028450159872
  near_miss_events: 2.1
  collisions: 0.8
  distance_travelled_m: 8.88411498709073
  min_separation_m: 0.10842022386991679
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
