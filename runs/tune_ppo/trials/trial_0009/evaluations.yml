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
  deviation_m: 0.6330574427086086
  near_miss_events: 3.0
  collisions: 3.5
  distance_travelled_m: 5.810035697960224
  min_separation_m: 0.10865013526223541
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.37843384114105166
  near_miss_events: 5.1
  collisions: 4.3
  distance_travelled_m: 10.576985827502684
  min_separation_m: 0.10760382183837097
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 600000
  deviation_m: 0.3678848052399212
  near_miss_events: 3.8
  collisions: 2.9
  distance_travelled_m: 15.231542493104694
  min_separation_m: 0.10692895650910401
  excess_safety_events: 0.0
  excess_distance_m: 1.844748006
  best: false
- timesteps: 800000
  deviation_m: 0.3033057208304428
  near_miss_events: 6.1
  collisions: 5.5
  distance_travelled_m: 16.388706022145776
  min_separation_m: 0.10554350732432301
  excess_safety_events: 0.0
  excess_distance_m: 3.001911536
  best: false
- timesteps: 1000000
  deviation_m: 0.23006406300948115
  near_miss_events: 3.8
  collisions: 4.1
  distance_travelled_m: 16.825582386123195
  min_separation_m: 0.10636668057484389
  excess_safety_events: 0.0
  excess_distance_m: 3.438787899
  best: false
- timesteps: 1200000
  deviation_m: 0.23590293563692413
  near_miss_events: 6.4
  collisions: 6.2
  distance_travelled_m: 17.53367761427456
  min_separation_m: 0.1061782293332784
  excess_safety_events: 0.0
  excess_distance_m: 4.146883128
  best: false
- timesteps: 1400000
  deviation_m: 0.17870638114689713
  near_miss_events: 7.4
  collisions: 6.5
  distance_travelled_m: 16.82138711966607
  min_separation_m: 0.1063982872814957
  excess_safety_events: 0.0
  excess_distance_m: 3.434592633
  best: false
- timesteps: 1600000
  deviation_m: 0.17864273709867845
  near_miss_events: 6.4
  collisions: 6.1
  distance_travelled_m: 15.301520608479148
  min_separation_m: 0.1064250069618123
  excess_safety_events: 0.0
  excess_distance_m: 1.914726122
  best: false
- timesteps: 1800000
  deviation_m: 0.17032608216795656
  near_miss_events: 6.6
  collisions: 5.8
  distance_travelled_m: 15.252804168715258
  min_separation_m: 0.10636723837306729
  excess_safety_events: 0.0
  excess_distance_m: 1.866009682
  best: false
- timesteps: 2000000
  deviation_m: 0.15914515527848744
  near_miss_events: 7.2
  collisions: 6.9
  distance_travelled_m: 15.02588059729895
  min_separation_m: 0.1064598877444096
  excess_safety_events: 0.0
  excess_distance_m: 1.639086111
  best: false
- timesteps: 2001920
  deviation_m: 0.15230246820119628
  near_miss_events: 6.9
  collisions: 7.3
  distance_travelled_m: 14.71472015633791
  min_separation_m: 0.10589769643857476
  excess_safety_events: 0.0
  excess_distance_m: 1.32792567
  best: false
