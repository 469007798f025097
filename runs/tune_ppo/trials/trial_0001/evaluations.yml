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
  deviation_m: 0.7928287322129614
  near_miss_events: 1.2
  collisions: 0.0
  distance_travelled_m: 1.810768208033873
  min_separation_m: 0.11255636548735216
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.6824241485056513
  near_miss_events: 2.0
  collisions: 1.8
  distance_travelled_m: 3.604121987719193
  min_separation_m: 0.10881618346947274
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 600000
  deviation_m: 0.6278317080351914
  near_miss_events: 2.2
  collisions: 1.3
  distance_travelled_m: 4.855948527567066
  min_separation_m: 0.10842945597006633
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 800000
  deviation_m: 0.5404898404258568
  near_miss_events: 1.8
  collisions: 0.6
  distance_travelled_m: 6.318281159214069
  min_separation_m: 0.10842417238580507
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1000000
  deviation_m: 0.5290836419961333
  near_miss_events: 2.3
  collisions: 1.7
  distance_travelled_m: 7.2989487954229535
  min_separation_m: 0.10858488632206746
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1200000
  deviation_m: 0.4619239673039116
  near_miss_events: 2.0
  collisions: 0.8
  distance_travelled_m: 8.199989375822392
  min_separation_m: 0.10837433849025753
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1400000
  deviation_m: 0.48384535056897865
  near_miss_events: 3.6
  collisions: 4.6
  distance_travelled_m: 8.878701804521224
  min_separation_m: 0.1076994179089018
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1600000
  deviation_m: 0.4527358971406083
  near_miss_events: 2.5
  collisions: 0.9
  distance_travelled_m: 11.43305643664447
  min_separation_m: 0.10836903892065561
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 1800000
  deviation_m: 0.37570410556890516
  near_miss_events: 3.6
  collisions: 3.7
  distance_travelled_m: 12.81713134546859
  min_separation_m: 0.1074539275574252
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 2000000
  deviation_m: 0.3266189122962128
  near_miss_events: 4.5
  collisions: 3.3
  distance_travelled_m: 14.20928231892772
  min_separation_m: 0.10625655947809874
  excess_safety_events: 0.0
  excess_distance_m: 0.822487832
  best: false
- timesteps: 2001920
  deviation_m: 0.32837220493345287
  near_miss_events: 3.9
  collisions: 2.9
  distance_travelled_m: 13.857491488591691
  min_separation_m: 0.10537599607584452
  excess_safety_events: 0.0
  excess_distance_m: 0.470697002
  best: false
