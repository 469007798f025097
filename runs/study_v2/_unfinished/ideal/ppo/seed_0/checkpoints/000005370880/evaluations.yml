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
  deviation_m: 0.24690819950620968
  near_miss_events: 3.4
  collisions: 3.2
  distance_travelled_m: 13.552394580944256
  min_separation_m: 0.10581444941199762
  excess_safety_events: 0.0
  excess_distance_m: 1.898429949
  best: true
- timesteps: 2560000
  deviation_m: 0.18440556445115036
  near_miss_events: 5.0
  collisions: 4.6
  distance_travelled_m: 16.841719022619472
  min_separation_m: 0.10473372554379606
  excess_safety_events: 0.35
  excess_distance_m: 5.18775439
  best: false
- timesteps: 3840000
  deviation_m: 0.16500374349008742
  near_miss_events: 4.85
  collisions: 4.9
  distance_travelled_m: 15.782903444221327
  min_separation_m: 0.10555772061515029
  excess_safety_events: 0.65
  excess_distance_m: 4.128938812
  best: false
- timesteps: 5120000
  deviation_m: 0.13255127776060846
  near_miss_events: 5.85
  collisions: 5.6
  distance_travelled_m: 17.373988043426436
  min_separation_m: 0.10446947382803976
  excess_safety_events: 1.35
  excess_distance_m: 5.720023411
  best: false
