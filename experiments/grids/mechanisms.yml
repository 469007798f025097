# The mechanisms experiment (swarm-eval mechanisms): when does taking turns pay?
# Declared before any of its results were computed (issue 15). Every cell runs the paper's
# potential-field controller on the same 20 seeds, so cells are paired seed by seed.
# Seeds 10000-10019 belong to the reported test range (10000 and up): nothing is tuned on them.
policy: potential-field
seeds: {first: 10000, count: 20}
scenarios:            # name and episode length (s)
  - {scenario: four_nodes_10, horizon_s: 60}
  - {scenario: four_nodes_10, horizon_s: 300}
  - {scenario: square_10, horizon_s: 60}
  - {scenario: square_10, horizon_s: 300}
  - {scenario: dense_20, horizon_s: 60}
channels:             # config overrides of each channel
  ideal: {radio_mac: ideal}
  aloha20: {radio_mac: aloha, radio_slots_per_step: 20}
  aloha10: {radio_mac: aloha, radio_slots_per_step: 10}
  aloha5: {radio_mac: aloha, radio_slots_per_step: 5}
  aloha3: {radio_mac: aloha, radio_slots_per_step: 3}
  tdma: {radio_mac: tdma, radio_slots_per_step: 10}
inactive_modes:       # what the robots of inactive nodes do
  scale0.25: {inactive_mode: scale, inactive_command_scale: 0.25}
  hold: {inactive_mode: hold, inactive_command_scale: 0.25}
  turn_only: {inactive_mode: turn_only, inactive_command_scale: 0.25}
inactive_tx_duty: [1.0, 0.25]   # packet rate of inactive robots as a fraction of the active 10 Hz
schedules: [alternating, simultaneous, adaptive]
# Cells that would repeat another are run once: the ideal channel ignores transmit rates (duty
# 0.25 is duty 1 there), and a simultaneous schedule has no inactive robots (one cell per channel).
# Paired differences reported: alternating - simultaneous and adaptive - simultaneous, per
# scenario, channel, duty and inactive mode, on final deviation, convergence time (restricted
# to the horizon) with the success fraction, distance, energy and near-misses.
