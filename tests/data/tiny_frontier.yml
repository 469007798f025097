# A tiny frontier study (2 settings, 3 episodes each of 30 steps): tests/test_frontier.py and
# tools/crash_test.py --command frontier run it.
reference: potential-field
test:
  seeds: {first: 10000, count: 3}
frontier:
  scenario: one_node_4
  set: {max_cycles: 30}
  controllers: [potential-field]
  cruise_speed_mps: [0.06, 0.16]
  clearance_m: [0.12]
