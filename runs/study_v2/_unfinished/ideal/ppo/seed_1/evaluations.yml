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
  deviation_m: 0.26913820724400195
  near_miss_events: 2.5
  collisions: 2.3
  distance_travelled_m: 12.753444310788236
  min_separation_m: 0.1069051870460234
  excess_safety_events: 0.0
  excess_distance_m: 1.099479679
  best: true
- timesteps: 2560000
  deviation_m: 0.1803758701502116
  near_miss_events: 3.3
  collisions: 3.0
  distance_travelled_m: 14.536615437243308
  min_separation_m: 0.10592421403344786
  excess_safety_events: 0.0
  excess_distance_m: 2.882650805
  best: false
- timesteps: 3840000
  deviation_m: 0.12904647458193827
  near_miss_events: 3.85
  collisions: 3.3
  distance_travelled_m: 14.833120173286229
  min_separation_m: 0.10577894097951093
  excess_safety_events: 0.0
  excess_distance_m: 3.179155541
  best: false
