# The learned-versus-analytic study (swarm-eval study, swarm-eval frontier): issue 19.
# Declared before any of its results were computed; nothing below is changed after a result is
# seen (a changed study is a new file with a new name, and the docs say why).
#
# Seed ranges (experiments/seeds.py): training runs seed their env copies from 64-bit children of
# the run seed (training/sb3_adapter.py copy_seeds), outside every reserved range; checkpoints are
# selected on 2000-2999; the reported numbers are computed once, on 10000 and up.

reference: potential-field       # the paper's controller, default gains: every ratio is against it

training:                        # every run, in every track
  robot_steps: 1920000           # the same budget for every run: a whole number of rollouts in both backends
                                 # (SB3: 375 x 4 copies x 128 steps x 10 robots; BenchMARL: 30 batches of 6,400 env-steps)
  seeds: [0, 1, 2, 3, 4]         # five training seeds per method and track
  eval_every_robot_steps: 192000 # a checkpoint is scored every this many robot-steps, and at the end

tracks:                          # a training config and the test scenarios its models play (names from test.scenarios)
  ideal:                         # the ideal channel: trained on four_nodes_10, zero-shot on square_10 and dense_20
    train: {scenario: four_nodes_10}
    test: [four_nodes_10, square_10, dense_20]
  radio:                         # radio-constrained: its observation adds packet ages, so it has runs of its own
    train: {scenario: four_nodes_10, set: {radio_mac: aloha, radio_slots_per_step: 5, radio_inactive_tx_hz: 2.5}}
    test: [four_nodes_10_aloha5]

methods:                         # swarm-train arguments of each method (beyond scenario, budget, seed)
  ippo:     {backend: benchmarl, algo: ippo}                     # BenchMARL IPPO: critic on the robot's own observation
  mappo:    {backend: benchmarl, algo: mappo}                    # BenchMARL MAPPO: centralised critic on state()
  ppo:      {backend: sb3, algo: ppo}                            # SB3 PPO, shared per-robot policy, from scratch
  residual: {backend: sb3, algo: ppo, residual: true}            # SB3 PPO residual on the reference controller (bound 0.3)

selection:                       # the checkpoint each run keeps: swarm-train's rule (training/selection.py)
  seeds: {first: 2000, count: 10}  # on the selection range; the rule's budget is the reference's on the same seeds

choice:                          # decided on the selection seeds only, before the test set is run
  # per track. best method: among the methods whose kept checkpoints (one per training seed; their rows in
  # evaluations.yml, seeds as in selection) have an IQM deviation ratio to the reference of at most
  # eligible_deviation_ratio, the one that meets the most goals (below) at the IQM ratio; ties: the lower
  # IQM deviation ratio; no method eligible: the lowest IQM deviation ratio
  # shipped (ideal track): that method's run whose kept checkpoint has the smallest checkpoint key
  # Amended (the eligibility bound) after the smoke run of the pipeline (70k robot-steps, 2 seeds) and after
  # the first three runs' selection rows existed, before any test-set episode of a learned policy: the smoke
  # run showed that a policy that barely moves meets the near-miss, collision and distance goals and would
  # be "best" under the rule without it. 1.5 is the deviation goal of the earlier shipped models (training.md).
  best_method: most_goals_on_selection
  eligible_deviation_ratio: 1.5
  shipped: smallest_checkpoint_key

test:                            # run once, after every run is trained and selected
  seeds: {first: 10000, count: 100}  # 100 paired episodes per scenario, the reference on the same seeds
  scenarios:                     # name: scenario and config overrides
    four_nodes_10: {scenario: four_nodes_10}
    square_10: {scenario: square_10}
    dense_20: {scenario: dense_20}
    four_nodes_10_aloha5: {scenario: four_nodes_10, set: {radio_mac: aloha, radio_slots_per_step: 5, radio_inactive_tx_hz: 2.5}}
  metrics: [deviation_m, near_misses, collisions, distance_m]
  aggregate: iqm                 # over training seeds: interquartile mean of the per-run ratio to the reference,
  bootstrap_reps: 50000          # 95 % percentile bootstrap over runs (rliable's method; experiments.stats.iqm_ci95)
  goal:                          # best method (ideal track), IQM over seeds, four_nodes_10, ratio to the reference: at most
    deviation_m: 0.9
    near_misses: 0.7
    collisions: 0.7
    distance_m: 1.05

frontier:                        # the reference's own trade-off: swarm-eval frontier, test seeds as above
  scenario: four_nodes_10
  controllers: [potential-field, potential-field-cautious]
  cruise_speed_mps: [0.06, 0.08, 0.10, 0.13, 0.16]
  clearance_m: [0.09, 0.12, 0.15]
