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
- timesteps: 256000
  deviation_m: 0.5327134225078753
  near_miss_events: 3.2
  collisions: 2.6
  distance_travelled_m: 7.291245669548594
  min_separation_m: 0.10830331862023905
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 448000
  deviation_m: 0.42797078378726
  near_miss_events: 5.0
  collisions: 5.8
  distance_travelled_m: 9.052766972789671
  min_separation_m: 0.10839938444561306
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 640000
  deviation_m: 0.39568045257049084
  near_miss_events: 4.4
  collisions: 3.4
  distance_travelled_m: 10.153767003696005
  min_separation_m: 0.10835636677042688
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: true
- timesteps: 832000
  deviation_m: 0.3985058181988035
  near_miss_events: 5.0
  collisions: 2.3
  distance_travelled_m: 10.796339363802067
  min_separation_m: 0.1086114601523197
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1024000
  deviation_m: 0.41823273543631345
  near_miss_events: 7.2
  collisions: 5.0
  distance_travelled_m: 11.18887333797511
  min_separation_m: 0.10718581417713066
  excess_safety_events: 0.0
  excess_distance_m: 0.0
  best: false
- timesteps: 1216000
  deviation_m: 0.3220458983196421
  near_miss_events: 9.3
  collisions: 9.6
  distance_travelled_m: 12.58026565596337
  min_separation_m: 0.10728517198375308
  excess_safety_events: 1.1
  excess_distance_m: 0.0
  best: false
- timesteps: 1408000
  deviation_m: 0.36263960884877683
  near_miss_events: 5.9
  collisions: 6.9
  distance_travelled_m: 13.434687762128757
  min_separation_m: 0.10785314823913421
  excess_safety_events: 0.0
  excess_distance_m: 0.047893275
  best: false
- timesteps: 1600000
  deviation_m: 0.284915031003645
  near_miss_events: 10.1
  collisions: 13.7
  distance_travelled_m: 14.427764025909159
  min_separation_m: 0.10564411406446149
  excess_safety_events: 5.7
  excess_distance_m: 1.040969539
  best: false
- timesteps: 1856000
  deviation_m: 0.332953191721249
  near_miss_events: 4.5
  collisions: 2.5
  distance_travelled_m: 14.598804019541845
  min_separation_m: 0.1080228441730613
  excess_safety_events: 0.0
  excess_distance_m: 1.212009533
  best: false
- timesteps: 2048000
  deviation_m: 0.3504564511269286
  near_miss_events: 4.0
  collisions: 2.4
  distance_travelled_m: 14.846872729106085
  min_separation_m: 0.10806424171401613
  excess_safety_events: 0.0
  excess_distance_m: 1.460078242
  best: false
