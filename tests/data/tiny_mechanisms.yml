# A tiny mechanisms grid (8 cells, 16 episodes of 15 steps): tests/test_mechanisms_cli.py and
# tools/crash_test.py --command mechanisms run it.
policy: potential-field
seeds: {first: 1000, count: 2}
scenarios:
  - {scenario: one_node_4, horizon_s: 1.5}
channels:
  ideal: {radio_mac: ideal}
  aloha3: {radio_mac: aloha, radio_slots_per_step: 3}
inactive_modes:
  scale0.25: {inactive_mode: scale, inactive_command_scale: 0.25}
  hold: {inactive_mode: hold}
inactive_tx_duty: [1.0, 0.25]
schedules: [alternating, simultaneous]
