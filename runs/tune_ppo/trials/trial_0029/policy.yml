algo: ppo
observation:
  obs_size: 42
  n_neighbours: 6
  obs_fields:
  - heading_sin
  - heading_cos
  - command_speed
  - command_turn
  - node_active
  - activation_phase
  - beacon_range_m
  - beacon_bearing_sin
  - beacon_bearing_cos
  - beacon_valid
  - slot_body_x_m
  - slot_body_y_m
  - nbr_range_m
  - nbr_bearing_sin
  - nbr_bearing_cos
  - nbr_valid
  - nbr_same_node
  range_bound_m: 4.0
  vector_bound_m: 4.173205080756888
action: per robot (forward speed, turn rate) fractions in [-1, 1]
residual: false
reference: null
residual_scale: null
trained_scenario: four_nodes_10
trained_n_robots: 10
also_trained_on: []
backend: sb3
