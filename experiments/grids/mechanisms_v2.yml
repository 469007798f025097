# Grid v2 of the mechanisms experiment (swarm-eval mechanisms, issue 32): is it taking turns, or
# transmitting less?  DECLARED BEFORE ANY OF ITS RESULTS: no cell of this file has been run.
# Grid v1 (mechanisms.yml) and its report stay as they are.  Every cell runs the paper's
# potential-field controller on the same 20 seeds, so cells are paired seed by seed.
# Seeds 10200-10219: in the reported test range (10000 and up), never used before (v1 used
# 10000-10019, the study and frontier 10000-10099), nothing is tuned on them.
version: 2
policy: potential-field
seeds: {first: 10200, count: 20}

# "Saturated" is a property of a cell's channel load, not of a scenario:
#   load = min(1, pi r^2 / A) * dt * (sum of the mean packet rates of robots and beacons) / S
# transmitters per slot within a receiver's interference range (r = radio_interference_range_m,
# A = arena area, dt = step, S = radio_slots_per_step; experiments.mechanisms_v2.channel_load).
# A group (scenario, horizon, channel) is in v2 when its simultaneous swarm's load reaches
# near_saturated_at; swarm-eval mechanisms --dry-run prints every cell's load.
saturation:
  saturated_at: 4.0        # transmitters per slot: ALOHA delivers about exp(-4) = 2 %
  near_saturated_at: 2.0   # about exp(-2) = 14 %
  selected_by: simultaneous
candidates:                # v1's scenarios and shared-channel ALOHA channels; the rule picks
  scenarios:
    - {scenario: four_nodes_10, horizon_s: 60}
    - {scenario: four_nodes_10, horizon_s: 300}
    - {scenario: square_10, horizon_s: 60}
    - {scenario: square_10, horizon_s: 300}
    - {scenario: dense_20, horizon_s: 60}
  channels: [aloha20, aloha10, aloha5, aloha3]
groups:                    # what the rule picks (the loader checks it); simultaneous load in brackets
  - {scenario: four_nodes_10, horizon_s: 60, channel: aloha5}    # 2.80, near-saturated
  - {scenario: four_nodes_10, horizon_s: 60, channel: aloha3}    # 4.67, saturated
  - {scenario: four_nodes_10, horizon_s: 300, channel: aloha5}
  - {scenario: four_nodes_10, horizon_s: 300, channel: aloha3}
  - {scenario: square_10, horizon_s: 60, channel: aloha5}
  - {scenario: square_10, horizon_s: 60, channel: aloha3}
  - {scenario: square_10, horizon_s: 300, channel: aloha5}
  - {scenario: square_10, horizon_s: 300, channel: aloha3}
  - {scenario: dense_20, horizon_s: 60, channel: aloha10}        # 2.40, near-saturated
  - {scenario: dense_20, horizon_s: 60, channel: aloha5}         # 4.80, saturated
  - {scenario: dense_20, horizon_s: 60, channel: aloha3}         # 8.00, saturated
channels:                  # config overrides of each channel
  aloha20: {radio_mac: aloha, radio_slots_per_step: 20}
  aloha10: {radio_mac: aloha, radio_slots_per_step: 10}
  aloha5: {radio_mac: aloha, radio_slots_per_step: 5}
  aloha3: {radio_mac: aloha, radio_slots_per_step: 3}
  tdma10: {radio_mac: tdma, radio_slots_per_step: 10}
  tdma5: {radio_mac: tdma, radio_slots_per_step: 5}
  tdma3: {radio_mac: tdma, radio_slots_per_step: 3}
inactive_modes:            # what the robots of inactive nodes do (v1's three)
  scale0.25: {inactive_mode: scale, inactive_command_scale: 0.25}
  hold: {inactive_mode: hold, inactive_command_scale: 0.25}
  turn_only: {inactive_mode: turn_only, inactive_command_scale: 0.25}
inactive_tx_duty: 0.25     # inactive robots send at 1/4 of the active 10 Hz (v1's paying case)
# The schedules of every group (experiments.mechanisms_v2.SCHEDULES):
#   simultaneous             every node active, every robot at 10 Hz (v1's baseline)
#   simultaneous_equal_load  every node active, every robot at the alternating swarm's mean rate
#                            10 * (1/n_nodes + (1 - 1/n_nodes) * 0.25) Hz = 4.375 Hz with 4 nodes
#                            (radio_active_tx_hz; beacons at 10 Hz as in every cell): equal load
#   simultaneous_tdma        every node active on TDMA with the group's slots per step (below)
#   alternating, adaptive    one node active at a time, inactive robots at 2.5 Hz, each inactive mode
controls:
  simultaneous_tdma: {aloha10: tdma10, aloha5: tdma5, aloha3: tdma3}
tests:                     # compared - baseline in every group (per inactive mode of compared)
  - {compared: alternating, baseline: simultaneous}             # v1's comparison, replicated
  - {compared: alternating, baseline: simultaneous_equal_load}  # turn-taking at equal channel load
  - {compared: adaptive, baseline: simultaneous_equal_load}     # the adaptive schedule at equal load
  - {compared: simultaneous_equal_load, baseline: simultaneous} # fewer packets alone
  - {compared: alternating, baseline: simultaneous_tdma}        # swarm takes turns vs channel takes turns
endpoints:
  primary:                 # each declared test on each of these is one test of the family
    - time_s               # convergence time restricted to the horizon (never settled = horizon), s; paired bootstrap
    - deviation_m          # final deviation at the horizon (mean over the last second), m; paired t
    - distance_m           # team distance travelled, m; paired t
    - near_misses          # team near-miss events; paired t
    - energy_j             # team energy, J; paired t
  secondary:               # reported, not in the family
    - success              # settled fraction; Newcombe (1998) paired interval (experiments.stats.paired_success_difference)
multiplicity:
  method: benjamini-hochberg   # experiments.stats.benjamini_hochberg (scipy.stats.false_discovery_control)
  q: 0.05
  family: every declared test x primary endpoint, all groups together (143 comparisons x 5 = 715 tests)
  p_values: two-sided; paired t-test, and for time_s the paired bootstrap p (experiments.stats.paired_bootstrap_p_value)
# A claim of the v2 report names its cells, n = 20, its interval and whether it survives BH.
