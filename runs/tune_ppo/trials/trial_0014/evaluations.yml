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
  deviation_m: 0.4715623136600454
  near_miss_events: 3.4
  collisions: 2.1
  distance_travelled_m: 7.129503421845024
  min_separation_m: 0.10836577034744856
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.44113800460752434
  near_miss_events: 2.3
  collisions: 1.1
  distance_travelled_m: 8.23605700478021
  min_separation_m: 0.10830677226281407
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 600000
  deviation_m: 0.3585879245740357
  near_miss_events: 3.7
  collisions: 2.3
  distance_travelled_m: 10.294212995578453
  min_separation_m: 0.10817733784275158
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 800000
  deviation_m: 0.3609603262635127
  near_miss_events: 3.5
  collisions: 3.0
  distance_travelled_m: 11.865578318963841
  min_separation_m: 0.10761161055995073
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1000000
  deviation_m: 0.33210164234330114
  near_miss_events: 4.9
  collisions: 5.1
  distance_travelled_m: 13.910212385151443
  min_separation_m: 0.10743726032524711
  excess_safety_events: 0.0
  excess_distance_m: 0.523417899
  best: false
- timesteps: 1200000
  deviation_m: 0.3090671506367534
  near_miss_events: 4.2
  collisions: 4.0
  distance_travelled_m: 15.747872484403768
  min_separation_m: 0.106322631569597
  excess_safety_events: 0.0
  excess_distance_m: 2.361077998
  best: false
- timesteps: 1400000
  deviation_m: 0.29925096823364417
  near_miss_events: 3.6
  collisions: 2.6
  distance_travelled_m: 16.447374514804196
  min_separation_m: 0.10603143055829475
  excess_safety_events: 0.0
  excess_distance_m: 3.060580028
  best: false
- timesteps: 1600000
  deviation_m: 0.2172003352263439
  near_miss_events: 5.1
  collisions: 4.0
  distance_travelled_m: 16.429020594010108
  min_separation_m: 0.10633033535783537
  excess_safety_events: 0.0
  excess_distance_m: 3.042226107
  best: false
- timesteps: 1800000
  deviation_m: 0.24113001546196106
  near_miss_events: 3.8
  collisions: 2.6
  distance_travelled_m: 16.781385218351012
  min_separation_m: 0.10627992468349692
  excess_safety_events: 0.0
  excess_distance_m: 3.394590732
  best: false
- timesteps: 2000000
  deviation_m: 0.20107606812774087
  near_miss_events: 4.6
  collisions: 8.0
  distance_travelled_m: 17.06512123285485
  min_separation_m: 0.10595541131896175
  excess_safety_events: 0.0
  excess_distance_m: 3.678326746
  best: false
- timesteps: 2001920
  deviation_m: 0.235530927085886
  near_miss_events: 4.6
  collisions: 5.8
  distance_travelled_m: 16.781443933800013
  min_separation_m: 0.10612937242447854
  excess_safety_events: 0.0
  excess_distance_m: 3.394649447
  best: false
