rule: 'best = lexicographically smallest (excess, distance_excess, deviation_m, near_miss_events),
  excess = max(0, collisions - budget.collisions) + max(0, near_miss_events - budget.near_miss_events),
  distance_excess = max(0, distance_travelled_m - budget.distance_travelled_m), all
  means per episode over the eval seeds; budget = the reference controller on the
  same seeds (distance: 1.2 x its distance travelled)'
budget:
  collisions: 4.2
  near_miss_events: 8.9
  deviation_m: 0.04619267067422918
  distance_travelled_m: 13.11152536134807
  source: potential-field
evaluations:
- timesteps: 200000
  deviation_m: 0.051463349352098106
  near_miss_events: 8.7
  collisions: 3.6
  distance_travelled_m: 11.97244583289183
  min_separation_m: 0.10848638751301408
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.04653480292258011
  near_miss_events: 8.4
  collisions: 4.3
  distance_travelled_m: 12.526720061468023
  min_separation_m: 0.10788865861602072
  excess_safety_events: 0.1
  excess_distance_m: 0.0
  best: false
- timesteps: 600000
  deviation_m: 0.05424294079818961
  near_miss_events: 8.0
  collisions: 3.5
  distance_travelled_m: 12.855128613519815
  min_separation_m: 0.10751523182146605
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 800000
  deviation_m: 0.06853554975855987
  near_miss_events: 7.8
  collisions: 3.8
  distance_travelled_m: 12.587753305181659
  min_separation_m: 0.10781858207881607
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1000000
  deviation_m: 0.05733255560077712
  near_miss_events: 7.2
  collisions: 4.2
  distance_travelled_m: 12.90236550699233
  min_separation_m: 0.10827340932049943
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1200000
  deviation_m: 0.06063906336026655
  near_miss_events: 7.9
  collisions: 2.7
  distance_travelled_m: 12.758886902638288
  min_separation_m: 0.10777623975369792
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1400000
  deviation_m: 0.06335329484603683
  near_miss_events: 8.3
  collisions: 3.2
  distance_travelled_m: 12.867420176352661
  min_separation_m: 0.10825859915638147
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1600000
  deviation_m: 0.06072355932311694
  near_miss_events: 8.7
  collisions: 5.2
  distance_travelled_m: 13.024616335528535
  min_separation_m: 0.10801171292224322
  excess_safety_events: 1.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1800000
  deviation_m: 0.06477933727899526
  near_miss_events: 8.3
  collisions: 4.0
  distance_travelled_m: 12.966837811902428
  min_separation_m: 0.1080780191928377
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 2000000
  deviation_m: 0.057687388503904334
  near_miss_events: 8.2
  collisions: 3.6
  distance_travelled_m: 13.06554255808111
  min_separation_m: 0.10771964844200496
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 2200000
  deviation_m: 0.0572576820947584
  near_miss_events: 7.5
  collisions: 2.5
  distance_travelled_m: 13.50778184523438
  min_separation_m: 0.10743885800180862
  excess_safety_events: 0.0
  excess_distance_m: 0.396256484
  best: false
- timesteps: 2400000
  deviation_m: 0.05697271085685925
  near_miss_events: 7.3
  collisions: 2.7
  distance_travelled_m: 13.409649343244118
  min_separation_m: 0.1075641358853199
  excess_safety_events: 0.0
  excess_distance_m: 0.298123982
  best: false
- timesteps: 2600000
  deviation_m: 0.045399797514593554
  near_miss_events: 7.2
  collisions: 2.4
  distance_travelled_m: 13.570674781020756
  min_separation_m: 0.10824663956157547
  excess_safety_events: 0.0
  excess_distance_m: 0.45914942
  best: false
- timesteps: 2800000
  deviation_m: 0.0668103379360453
  near_miss_events: 7.5
  collisions: 3.2
  distance_travelled_m: 13.409883218485671
  min_separation_m: 0.10757191351936969
  excess_safety_events: 0.0
  excess_distance_m: 0.298357857
  best: false
- timesteps: 3000000
  deviation_m: 0.06238229992620235
  near_miss_events: 7.2
  collisions: 2.5
  distance_travelled_m: 13.692130488324334
  min_separation_m: 0.10830968777812805
  excess_safety_events: 0.0
  excess_distance_m: 0.580605127
  best: false
- timesteps: 3000320
  deviation_m: 0.05986630711814648
  near_miss_events: 7.2
  collisions: 3.7
  distance_travelled_m: 13.956216939926964
  min_separation_m: 0.10717447753936717
  excess_safety_events: 0.0
  excess_distance_m: 0.844691579
  best: false
