scenario: four_nodes_10
robot:
  diameter_m: 0.11
  mass_kg: 0.25
  max_speed_mps: 0.2
  max_turn_rate_radps: 3.6
  max_drive_force_n: 2.0
  max_drive_torque_nm: 0.05
  axle_length_m: 0.11
  wheel_radius_m: 0.016
  motor_gain_n_per_unit: 1.0
arena:
  width_m: 3.2
  height_m: 2.0
  wall_thickness_m: 0.05
  obstacles: []
physics:
  dt_s: 0.1
  substeps: 4
  collision_slop_m: 0.001
  solver_iterations: 10
  substep_lag: false
sensors:
  noise: true
  comm_range_m: 2.0
  n_neighbours: 6
  n_sensed_extra: 3
  ir_min_range_m: 0.1
  ir_max_range_m: 0.8
  ir_noise_frac: 0.03
  ir_dropout_prob: 0.035
  ir_outlier_prob: 0.014
  ir_crosstalk_per_emitter: 0.0
  ir_foldback: true
  ir_occlusion: true
  ir_static_rays: 0
  rssi_ref_dbm: -59.0
  rssi_path_loss_exp: 2.0
  rssi_shadowing_db: 3.0
  rssi_fading_db: 3.0
  kalman_process_var_db2: 0.01
  kalman_meas_var_db2: 9.0
  fusion: inverse_variance
  fusion_alpha: 0.5
  fusion_gate: history
  fusion_gate_sigma: 3.0
  fusion_history_s: 0.5
  fusion_history_closing_mps: 0.4
  bearing_noise_rad: 0.05235987755982989
  heading_noise_rad: 0.05235987755982989
  heading_bias_rms_rad: 0.0
  heading_bias_wavelength_m: 1.5
radio:
  radio_mac: ideal
  radio_slots_per_step: 10
  radio_interference_range_m: 2.0
  radio_sensitivity_dbm: -75.0
  radio_sensitivity_width_db: 2.0
  radio_active_tx_hz: 10.0
  radio_inactive_tx_hz: 10.0
  radio_beacon_tx_hz: 10.0
  radio_beacons_share_channel: true
  radio_expire_s: 1.0
energy:
  energy_per_metre_j: 2.0
  energy_drive_power_w: 0.5
  energy_idle_power_w: 0.2
  energy_per_packet_sent_j: 0.0002
  energy_per_packet_received_j: 0.0001
  battery_capacity_j: 13000.0
  battery_depletion: false
activation:
  activation: alternating
  switch_interval_s: 3.0
  activation_order: []
  inactive_mode: scale
  inactive_command_scale: 0.25
  hold_clearance_m: 0.15
  adaptive_min_dwell_s: 1.0
  adaptive_max_dwell_s: 6.0
  adaptive_settled_m: 0.05
formation:
  nodes:
  - beacon_xy_m:
    - 1.6000000000000003
    - 1.3464101615137753
    n_robots: 3
    shape: points
    spacing_m: 0.3
    rotation_rad: 0.0
    points_m:
    - - -2.220446049250313e-16
      - 0.17320508075688767
    - - -0.15000000000000013
      - -0.08660254037844384
    - - 0.1499999999999997
      - -0.08660254037844384
    waypoints_m: []
    beacon_speed_mps: 0.0
    loop_waypoints: true
  - beacon_xy_m:
    - 1.3
    - 0.8267949192431123
    n_robots: 3
    shape: points
    spacing_m: 0.3
    rotation_rad: 0.0
    points_m:
    - - 0.0
      - 0.17320508075688767
    - - -0.1499999999999999
      - -0.08660254037844384
    - - 0.15000000000000013
      - -0.08660254037844384
    waypoints_m: []
    beacon_speed_mps: 0.0
    loop_waypoints: true
  - beacon_xy_m:
    - 1.9000000000000001
    - 0.8267949192431123
    n_robots: 3
    shape: points
    spacing_m: 0.3
    rotation_rad: 0.0
    points_m:
    - - 0.0
      - 0.17320508075688767
    - - -0.15000000000000013
      - -0.08660254037844384
    - - 0.1499999999999997
      - -0.08660254037844384
    waypoints_m: []
    beacon_speed_mps: 0.0
    loop_waypoints: true
  - beacon_xy_m:
    - 1.6
    - 1.0
    n_robots: 1
    shape: ring
    spacing_m: 0.3
    rotation_rad: 0.0
    points_m: []
    waypoints_m: []
    beacon_speed_mps: 0.0
    loop_waypoints: true
  assignment: index
  spawn_region_m:
  - 0.3
  - 0.3
  - 2.9
  - 1.7
  spawn_clearance_m: 0.04
reward:
  formation_weight: 10.0
  deviation_weight: 1.0
  distance_weight: 0.5
  energy_weight: 0.0
  near_miss_weight: 1.0
  collision_weight: 5.0
  team_mix: 0.0
  shaping_gamma: 0.99
  success_bonus: 0.0
  reward_preset: v2
  settled_bonus: 0.5
  settled_speed_mps: 0.01
  in_slot_distance_weight: 50.0
  final_deviation_weight: 100.0
metrics:
  near_miss_m: 0.15
  near_miss_rearm_m: 0.17
  convergence_tol_m: 0.05
episode:
  max_cycles: 600
  terminate_on_success: false
control:
  dynamics: kinematic
  low_level: adaptive
  param_uncertainty: 0.0
  disturbance_frac: 0.0
  ll_drag_linear_nspm: 0.5
  ll_drag_angular_nmsprad: 0.002
  ll_bandwidth_radps: 12.0
  ll_adapt_rate_per_s: 50.0
  ll_adapt_sigma_per_s: 0.5
  ll_adapt_gain_max: 0.3
  ll_robust_gain_frac: 0.15
  ll_boundary_layer_frac: 0.3
  ll_sliding_lambda_per_s: 5.0
  rls_rate: control
  rls_memory_s: 5.0
  rls_initial_cov: 1.0
  rls_max_cov_trace: 10.0
  rls_min_excitation: 0.05
  rls_param_min_frac: 0.5
  rls_param_max_frac: 2.0
  action_type: continuous
  action_table: []
  message_dim: 0
  message_levels: 2
render:
  width_px: 640
  trail_steps: 30
  render_fps: 10
safety:
  safety_filter: 'off'
  cbf_safe_distance_m: 0.16
  cbf_lookahead_m: 0.03
  cbf_gamma_per_s: 2.0
  cbf_share: 0.5
  cbf_foldback_band_m: 0.0
  cbf_static_safe_distance_m: 0.18
  cbf_pair_radii: false
  cbf_radius_margin_m: 0.03
  cbf_deadlock_turn: 0.0
  cbf_deadlock_ratio: 0.25
  cbf_speed_weight: 1.0
  cbf_slot_relax_m: 0.0
  cbf_preset: ''
task:
  task: formation
