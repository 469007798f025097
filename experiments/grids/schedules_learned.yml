# Learned schedules (issue 32, item 4): a scheduler that picks the active node every decision
# period from what the channel and the swarm show it, against the best fixed timer.
# DECLARED BEFORE ANY TEST-SEED RESULT: no test seed of this file has been run when it is committed.
# Run: python -m experiments.schedules_learned --stage all (experiments/schedules_learned.py).
version: 1
policy: potential-field      # the robots run the paper's controller in every cell
grid_v2: experiments/grids/mechanisms_v2.yml   # the cells' configs are v2's (MechanismsGridV2.config)
# The cells: every 60 s group of grid v2 whose simultaneous swarm's channel load reaches v2's
# saturated_at = 4 transmitters per slot (experiments.mechanisms_v2.channel_load; the 300 s groups
# are left out for cost), one channel per scenario: its fewest slots (for dense_20, aloha3 at 8.00;
# its aloha5 group at 4.80 is left out for cost).  Loads of the simultaneous swarm in brackets.
# Revised before any test-seed result (02:22 UTC): the machine ran at load 16 on 2 cores, about 8x
# slower than the first estimate, so dense_20 aloha5, the 8 s timer, half the training episodes
# and the 2 s decision period were dropped; no test seed had been run (only tuning seeds 1000-1019
# of four_nodes_10 and square_10 at 0.5 s and 1 s).
cells:
  - {scenario: four_nodes_10, horizon_s: 60, channel: aloha3}   # 4.67
  - {scenario: square_10, horizon_s: 60, channel: aloha3}       # 4.67
  - {scenario: dense_20, horizon_s: 60, channel: aloha3}        # 8.00
inactive_mode: scale0.25     # v2's first inactive mode (v1's headline); inactive robots at duty 0.25
seeds:
  tuning: {first: 1000, count: 20}      # the fixed timer's grid search (tuning range 1000-1999)
  training: {first: 1100, count: 32}    # the bandit's training episodes (tuning range), batches of 16
  selection: {first: 2000, count: 20}   # the learned scheduler's decision period (model selection 2000-2999)
  test: {first: 10200, count: 20}       # v2's test seeds: the reported comparison, nothing chosen on them
objective: time_s            # tuning and selection: lowest mean restricted convergence time, s (ties: deviation_m)
schedules:
  learned:                   # training.scheduler.BanditScheduler: linear Thompson-sampling contextual bandit
    n_active: 1              # one node at a time: the alternating timer's channel load
    decision_period_s: [0.5, 1.0]   # candidates, one trained per cell, chosen on the selection seeds
    near_miss_penalty_m: 0.002           # reward = deviation decrease over the period - this per near-miss
    prior_precision: 1.0
    noise_scale: 0.01
    batch: 16
    training_seed: 0
  tuned_timer:               # v2's alternating cell with switch_interval_s tuned per cell on the tuning seeds
    switch_interval_s: [0.5, 1.0, 2.0, 3.0, 5.0]
  adaptive: {}               # v2's adaptive cell, the rule at its defaults (not tuned)
  simultaneous_equal_load: {}  # v2's control: every node active, every robot at 4.375 Hz (equal load)
tests:                       # compared - baseline, per cell, on every primary endpoint
  - {compared: learned, baseline: tuned_timer}
  - {compared: learned, baseline: adaptive}
  - {compared: learned, baseline: simultaneous_equal_load}
endpoints:
  primary:                   # v2's
    - time_s                 # convergence time restricted to the horizon, s; paired bootstrap p
    - deviation_m            # final deviation (mean over the last second), m; paired t
    - distance_m             # team distance travelled, m; paired t
    - near_misses            # team near-miss events; paired t
    - energy_j               # team energy, J; paired t
  secondary:
    - success                # settled fraction; Newcombe's paired interval (experiments.stats.paired_success_difference)
multiplicity:
  method: benjamini-hochberg # experiments.stats.benjamini_hochberg, two-sided p
  q: 0.05
  family: 3 cells x 3 tests x 5 primary endpoints = 45 tests
# The claim: the learned scheduler beats the tuned timer in a cell on an endpoint when its test
# survives BH and the difference is in the better direction (lower for every primary endpoint).
cost:                        # estimated at ~0.4 s (10 robots) / 1 s (20 robots) per episode on an idle core
  episodes: 900              # tuning 5 x 3 x 20 + training 2 x 3 x 32 + selection 2 x 3 x 20 + test 4 x 3 x 20
  cpu_hours: 0.15            # about 1.5 h of wall time with 2 processes at the load of 02:20 UTC (16 on 2 cores)
