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
  deviation_m: 0.36569045149700574
  near_miss_events: 4.3
  collisions: 4.2
  distance_travelled_m: 10.812376873728374
  min_separation_m: 0.1071415378257053
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 400000
  deviation_m: 0.4128958023357173
  near_miss_events: 3.9
  collisions: 4.8
  distance_travelled_m: 14.4175713994935
  min_separation_m: 0.10828279070720721
  excess_safety_events: 0.0
  excess_distance_m: 1.030776913
  best: false
- timesteps: 600000
  deviation_m: 0.2642173708574587
  near_miss_events: 5.6
  collisions: 6.1
  distance_travelled_m: 19.3537817821043
  min_separation_m: 0.10719027180631041
  excess_safety_events: 0.0
  excess_distance_m: 5.966987295
  best: false
- timesteps: 800000
  deviation_m: 0.22062316527939746
  near_miss_events: 5.0
  collisions: 4.5
  distance_travelled_m: 21.31598651202475
  min_separation_m: 0.10614890488748953
  excess_safety_events: 0.0
  excess_distance_m: 7.929192025
  best: false
- timesteps: 1000000
  deviation_m: 0.17533384904181146
  near_miss_events: 7.3
  collisions: 9.9
  distance_travelled_m: 22.49981370009464
  min_separation_m: 0.10541176753768038
  excess_safety_events: 1.4
  excess_distance_m: 9.113019213
  best: false
- timesteps: 1200000
  deviation_m: 0.15370909205753797
  near_miss_events: 9.5
  collisions: 14.6
  distance_travelled_m: 22.92417388412973
  min_separation_m: 0.1041061719718681
  excess_safety_events: 6.1
  excess_distance_m: 9.537379397
  best: false
- timesteps: 1400000
  deviation_m: 0.13737336524323357
  near_miss_events: 9.2
  collisions: 10.5
  distance_travelled_m: 23.589865196399693
  min_separation_m: 0.1047758065511564
  excess_safety_events: 2.0
  excess_distance_m: 10.20307071
  best: false
- timesteps: 1600000
  deviation_m: 0.10069824302005641
  near_miss_events: 7.0
  collisions: 9.9
  distance_travelled_m: 24.631200851402035
  min_separation_m: 0.10575447025872599
  excess_safety_events: 1.4
  excess_distance_m: 11.244406365
  best: false
- timesteps: 1800000
  deviation_m: 0.12843577938322578
  near_miss_events: 6.5
  collisions: 7.5
  distance_travelled_m: 25.40680584804641
  min_separation_m: 0.10624032474062332
  excess_safety_events: 0.0
  excess_distance_m: 12.020011361
  best: false
- timesteps: 2000000
  deviation_m: 0.10555281782479672
  near_miss_events: 8.0
  collisions: 8.7
  distance_travelled_m: 25.16206699075507
  min_separation_m: 0.1050339623718244
  excess_safety_events: 0.2
  excess_distance_m: 11.775272504
  best: false
- timesteps: 2007040
  deviation_m: 0.10819897629558672
  near_miss_events: 7.6
  collisions: 9.6
  distance_travelled_m: 25.81040416179757
  min_separation_m: 0.10506384357016611
  excess_safety_events: 1.1
  excess_distance_m: 12.423609675
  best: false
