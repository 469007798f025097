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
  deviation_m: 0.38262899622742874
  near_miss_events: 3.3
  collisions: 2.15
  distance_travelled_m: 11.002641219414546
  min_separation_m: 0.10708104709402606
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 2560000
  deviation_m: 0.2909048868422619
  near_miss_events: 5.85
  collisions: 5.25
  distance_travelled_m: 14.231897781664017
  min_separation_m: 0.10548130133032975
  excess_safety_events: 1.0
  excess_distance_m: 2.577933149
  best: false
- timesteps: 3840000
  deviation_m: 0.2934770119491795
  near_miss_events: 3.25
  collisions: 2.95
  distance_travelled_m: 15.060690851680473
  min_separation_m: 0.1071653234419789
  excess_safety_events: 0.0
  excess_distance_m: 3.406726219
  best: false
- timesteps: 5120000
  deviation_m: 0.25999059462520574
  near_miss_events: 4.55
  collisions: 4.75
  distance_travelled_m: 16.71182252125737
  min_separation_m: 0.10504152997981989
  excess_safety_events: 0.5
  excess_distance_m: 5.057857889
  best: false
- timesteps: 6400000
  deviation_m: 0.2577367500517712
  near_miss_events: 5.0
  collisions: 2.95
  distance_travelled_m: 17.349328127472273
  min_separation_m: 0.10247786491584053
  excess_safety_events: 0.0
  excess_distance_m: 5.695363495
  best: false
