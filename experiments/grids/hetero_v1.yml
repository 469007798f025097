# The heterogeneous learned study (swarm-eval study --study experiments/grids/hetero_v1.yml run ...): MAPPO
# with one policy shared by every robot against MAPPO with one policy per robot type (BenchMARL
# agent groups, swarm-train --group-by type), on hetero_10 (three robot types in typed slots).
# Declared before any of its results were computed; nothing below is changed after a result is
# seen (a changed study is a new file with a new name, and the docs say why).
#
# Seed ranges (experiments/seeds.py): training runs seed their env copies from the run seed (copy
# seeds outside every reserved range); checkpoints are selected on 2000-2999; the reported numbers
# are computed once, on 10500-10599 (the heterogeneous swarms' test set, unused by any earlier table;
# the controller's heterogeneous evaluation uses the same seeds).
#
# Budget and reward as learning v2 declares them (docs/training.md, "Reward v2" and "Budgets to
# convergence"): reward_preset v2; the stopping rule (eval.stop_rule in hetero_v1_benchmarl.yml):
# at least 20M robot-steps, then a run stops once its last 20 % of robot-steps improved its best
# selection-seed deviation by less than 5 %; else at the cap below.
#
# Machine hours (declared up front), measured with tools/hetero_train_cost.py (BenchMARL MAPPO, the
# packaged hyperparameters: 32 copies, batches of 6,400 frames = 64,000 robot-steps; four_nodes_10
# with hetero_10's three types in its slots, reward v2; 128,000 robot-steps per run, learning wall
# without evaluations) in four rounds on this 2-core machine while other jobs shared it: shared
# 3,396 / 1,614 / 1,307 / 1,607 robot-steps/s, per type 1,826 / 1,304 / 1,133 / 1,210 (per-type /
# shared time 1.86x, 1.24x, 1.15x, 1.33x: one optimiser pass per group). At the medians (1,610 and
# 1,260 robot-steps/s): 5 x 40M / 1,610 + 5 x 40M / 1,260 = 79 h of training at the cap (39 h if
# every run stops at 20M), plus the checkpoint evaluations (25 rows of 10 episodes per run at the
# cap, about 7 h) and the test set (2 x 5 runs + the reference, 100 episodes each, about 3 h):
# about 90 machine hours at the cap, 46 at the minimum; an idle machine (the first round) about half.

reference: potential-field       # the paper's controller, default gains: every ratio is against it

machine_hours: 90                # the estimate above, at the cap (every run to 40M robot-steps)

training:                        # every run, in every track
  robot_steps: 40000000          # the cap: 625 batches of 64,000 robot-steps (BenchMARL: 6,400 frames x 10 robots)
  seeds: [0, 1, 2, 3, 4]         # five training seeds per method
  eval_every_robot_steps: 1600000  # a checkpoint is scored every 25 batches, and at the end (the stop rule reads these rows)
  hyperparams: hetero_v1_benchmarl.yml   # beside this file: the packaged BenchMARL table + learning v2's stop rule

tracks:                          # a training config and the test scenarios its models play (names from test.scenarios)
  hetero:                        # hetero_10 with reward v2; per-type policies act on the slots they trained on, so
                                 # hetero_dense_20 (other types in other slots) is not a test scenario of this study
    train: {scenario: hetero_10, set: {reward_preset: v2}}
    test: [hetero_10]

methods:                         # swarm-train arguments of each method (beyond scenario, budget, seed)
  mappo_shared:   {backend: benchmarl, algo: mappo}                  # one policy for all robots, the type in the observation
  mappo_per_type: {backend: benchmarl, algo: mappo, group_by: type}  # one policy (and critic) per robot type: large, small, leader

selection:                       # the checkpoint each run keeps: swarm-train's rule (training/selection.py)
  seeds: {first: 2000, count: 10}  # on the selection range; the rule's budget is the reference's on the same seeds

choice:                          # as the first study (experiments/grids/study.yml): decided on the selection seeds only
  best_method: most_goals_on_selection
  eligible_deviation_ratio: 1.5
  shipped: smallest_checkpoint_key

test:                            # run once, after every run is trained and selected
  seeds: {first: 10500, count: 100}  # 100 paired episodes, the reference on the same seeds
  scenarios:
    hetero_10: {scenario: hetero_10}
  metrics: [deviation_m, near_misses, collisions, distance_m]
  by_type: true                  # and each metric per robot type (deviation, contacts by type pair, energy by type)
  aggregate: iqm                 # over training seeds: interquartile mean of the per-run ratio to the reference,
  bootstrap_reps: 50000          # 95 % percentile bootstrap over runs (experiments.stats.iqm_ci95)
  # The question: do per-type policies beat one shared policy? Reported per metric (team and by type): each
  # method's IQM ratio to the reference with its interval, and per-type minus shared with a 95 % bootstrap
  # interval over the 5 + 5 runs; an interval that excludes 0 is a difference, else none is claimed.
  goal:                          # the first study's goal, as a bar for both methods (IQM ratio to the reference)
    deviation_m: 0.9
    near_misses: 0.7
    collisions: 0.7
    distance_m: 1.05

frontier:                        # the reference's own trade-off on hetero_10: swarm-eval frontier, test seeds as above
  scenario: hetero_10
  controllers: [potential-field]
  cruise_speed_mps: [0.06, 0.08, 0.10, 0.13, 0.16]
  clearance_m: [0.09, 0.12, 0.15]
