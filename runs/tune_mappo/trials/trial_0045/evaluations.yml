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
  deviation_m: 0.6600006191888416
  near_miss_events: 4.0
  collisions: 3.7
  distance_travelled_m: 9.134582957697752
  min_separation_m: 0.10852725092178564
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.4730023882205888
  near_miss_events: 6.1
  collisions: 4.1
  distance_travelled_m: 9.620759465759509
  min_separation_m: 0.1084975969048075
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.6290765878634813
  near_miss_events: 2.2
  collisions: 1.7
  distance_travelled_m: 9.198572592091901
  min_separation_m: 0.10858637888519551
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
