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
  deviation_m: 0.11950474589031605
  near_miss_events: 7.9
  collisions: 6.7
  distance_travelled_m: 16.233541960052513
  min_separation_m: 0.10792423909770946
  excess_safety_events: 2.45
  excess_distance_m: 4.579577328
  best: true
- timesteps: 2560000
  deviation_m: 0.10424805865885663
  near_miss_events: 5.6
  collisions: 3.65
  distance_travelled_m: 15.806443630326536
  min_separation_m: 0.10801983342608956
  excess_safety_events: 0.0
  excess_distance_m: 4.152478998
  best: true
- timesteps: 3840000
  deviation_m: 0.09790848496575719
  near_miss_events: 6.05
  collisions: 4.55
  distance_travelled_m: 15.01001430964007
  min_separation_m: 0.10721677875698028
  excess_safety_events: 0.3
  excess_distance_m: 3.356049677
  best: false
- timesteps: 5120000
  deviation_m: 0.08826147244115821
  near_miss_events: 5.2
  collisions: 3.9
  distance_travelled_m: 13.225294405803638
  min_separation_m: 0.10821576689602355
  excess_safety_events: 0.0
  excess_distance_m: 1.571329774
  best: true
- timesteps: 6400000
  deviation_m: 0.10597002138506013
  near_miss_events: 4.15
  collisions: 2.8
  distance_travelled_m: 14.163419989098074
  min_separation_m: 0.10840409962177408
  excess_safety_events: 0.0
  excess_distance_m: 2.509455357
  best: false
