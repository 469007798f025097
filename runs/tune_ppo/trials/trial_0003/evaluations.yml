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
  deviation_m: 0.7026573784980299
  near_miss_events: 1.5
  collisions: 0.9
  distance_travelled_m: 5.174175258615898
  min_separation_m: 0.10882030501189933
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.44843178014124446
  near_miss_events: 4.1
  collisions: 3.4
  distance_travelled_m: 9.973182029473158
  min_separation_m: 0.10848317167960178
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 600000
  deviation_m: 0.27210147280283026
  near_miss_events: 6.4
  collisions: 9.4
  distance_travelled_m: 14.819913957724996
  min_separation_m: 0.10668209407951647
  excess_safety_events: 0.9
  excess_distance_m: 1.433119471
  best: false
- timesteps: 800000
  deviation_m: 0.29931464894345505
  near_miss_events: 5.2
  collisions: 5.9
  distance_travelled_m: 19.267706438467922
  min_separation_m: 0.10546499492992772
  excess_safety_events: 0.0
  excess_distance_m: 5.880911952
  best: false
- timesteps: 1000000
  deviation_m: 0.3239380817939555
  near_miss_events: 5.8
  collisions: 5.7
  distance_travelled_m: 22.18094656827108
  min_separation_m: 0.1059341184781033
  excess_safety_events: 0.0
  excess_distance_m: 8.794152082
  best: false
- timesteps: 1200000
  deviation_m: 0.17728299143173828
  near_miss_events: 7.7
  collisions: 11.5
  distance_travelled_m: 19.38880017351962
  min_separation_m: 0.10577255089778119
  excess_safety_events: 3.0
  excess_distance_m: 6.002005687
  best: false
- timesteps: 1400000
  deviation_m: 0.22746028112790767
  near_miss_events: 5.1
  collisions: 6.0
  distance_travelled_m: 20.4607827242582
  min_separation_m: 0.1060556260732597
  excess_safety_events: 0.0
  excess_distance_m: 7.073988238
  best: false
- timesteps: 1600000
  deviation_m: 0.1393033762247226
  near_miss_events: 6.7
  collisions: 6.6
  distance_travelled_m: 21.913441979403835
  min_separation_m: 0.10325642083120255
  excess_safety_events: 0.0
  excess_distance_m: 8.526647493
  best: false
- timesteps: 1800000
  deviation_m: 0.14683210554070536
  near_miss_events: 6.8
  collisions: 8.7
  distance_travelled_m: 20.79005408351337
  min_separation_m: 0.10520091441073086
  excess_safety_events: 0.2
  excess_distance_m: 7.403259597
  best: false
- timesteps: 2000000
  deviation_m: 0.12608376976894528
  near_miss_events: 7.4
  collisions: 8.1
  distance_travelled_m: 18.675047782867505
  min_separation_m: 0.10545202182457232
  excess_safety_events: 0.0
  excess_distance_m: 5.288253296
  best: false
- timesteps: 2007040
  deviation_m: 0.13710095110205633
  near_miss_events: 8.1
  collisions: 10.4
  distance_travelled_m: 19.04171188459095
  min_separation_m: 0.10590267826681786
  excess_safety_events: 1.9
  excess_distance_m: 5.654917398
  best: false
