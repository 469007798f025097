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
- timesteps: 7680000
  deviation_m: 0.2835508659940171
  near_miss_events: 4.45
  collisions: 2.45
  distance_travelled_m: 17.730736227145055
  min_separation_m: 0.1062528097296175
  excess_safety_events: 0.0
  excess_distance_m: 6.076771595
  best: false
- timesteps: 8960000
  deviation_m: 0.2819270578687681
  near_miss_events: 4.0
  collisions: 4.3
  distance_travelled_m: 17.199471457965586
  min_separation_m: 0.10485627355648978
  excess_safety_events: 0.05
  excess_distance_m: 5.545506826
  best: false
- timesteps: 10240000
  deviation_m: 0.2781268190002547
  near_miss_events: 3.25
  collisions: 2.0
  distance_travelled_m: 16.26082669495141
  min_separation_m: 0.10676025993166474
  excess_safety_events: 0.0
  excess_distance_m: 4.606862063
  best: false
- timesteps: 11520000
  deviation_m: 0.2682885160529593
  near_miss_events: 3.9
  collisions: 4.25
  distance_travelled_m: 16.51038834349447
  min_separation_m: 0.10568089870845179
  excess_safety_events: 0.0
  excess_distance_m: 4.856423711
  best: false
- timesteps: 12800000
  deviation_m: 0.2547588992311106
  near_miss_events: 4.5
  collisions: 2.95
  distance_travelled_m: 16.922014367526657
  min_separation_m: 0.10659225968517971
  excess_safety_events: 0.0
  excess_distance_m: 5.268049735
  best: false
- timesteps: 14080000
  deviation_m: 0.26158378022800244
  near_miss_events: 3.3
  collisions: 2.6
  distance_travelled_m: 16.48003475868038
  min_separation_m: 0.10322980423933034
  excess_safety_events: 0.0
  excess_distance_m: 4.826070126
  best: false
- timesteps: 15360000
  deviation_m: 0.2719560423302869
  near_miss_events: 3.0
  collisions: 1.9
  distance_travelled_m: 16.73734916247841
  min_separation_m: 0.10430022761257594
  excess_safety_events: 0.0
  excess_distance_m: 5.08338453
  best: false
- timesteps: 16640000
  deviation_m: 0.2704617051010293
  near_miss_events: 2.9
  collisions: 2.9
  distance_travelled_m: 16.63268085579441
  min_separation_m: 0.10589383823520071
  excess_safety_events: 0.0
  excess_distance_m: 4.978716224
  best: false
- timesteps: 17920000
  deviation_m: 0.27841925933543293
  near_miss_events: 3.3
  collisions: 1.95
  distance_travelled_m: 16.74826337263368
  min_separation_m: 0.10780023639670082
  excess_safety_events: 0.0
  excess_distance_m: 5.09429874
  best: false
- timesteps: 19200000
  deviation_m: 0.2813248745983735
  near_miss_events: 3.65
  collisions: 1.35
  distance_travelled_m: 16.76828599517479
  min_separation_m: 0.10533615461127754
  excess_safety_events: 0.0
  excess_distance_m: 5.114321363
  best: false
- timesteps: 20480000
  deviation_m: 0.2781752139781245
  near_miss_events: 3.0
  collisions: 1.55
  distance_travelled_m: 16.463884148156506
  min_separation_m: 0.10599117739866964
  excess_safety_events: 0.0
  excess_distance_m: 4.809919516
  best: false
