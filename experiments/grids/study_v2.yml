# Study v2 (issue 33 item 6): learned control against the paper's controller, trained to convergence
# on the reward v2, tuned, with memory and warm starts.  Declared in this commit, before any of its
# results; study v1 (study.yml) stays as it is.  Nothing below changes after a result is seen (a
# changed study is a new file with a new name, and the docs say why).
#
# Run (resumable across sessions; each finished run's records committed as it finishes):
#   nice -n 10 swarm-eval study run --spec experiments/grids/study_v2.yml --runs runs/study_v2 --commit --max-hours 2.5
# then, once every run is finished: swarm-eval frontier --study experiments/grids/study_v2.yml ...
# and swarm-eval study --study experiments/grids/study_v2.yml report --runs runs/study_v2 ...
#
# MACHINE HOURS, up front (core-hours: CPU seconds of one short swarm-train run per method, 128,000
# robot-steps with one 20-episode evaluation, the declared defaults for the tuned values; measured
# on this 2-core machine on 2026-12-25 02:40-03:18 UTC under a load of 13-27 from other sessions,
# so +-40 %: two methods with the same PPO loop measured 121 and 195 CPU s per million
# robot-steps; `nice -n 10 python tools/study_hours.py --timesteps 128000` (bc_mappo added at 03:12 with
# --reuse of the first JSON), docs/results/study_v2_hours.json):
#   the 35 runs of the study:   22.5 h if every run stops at its minimum, 62.6 h if every run goes to the cap
#                               (per run at the cap: mappo 1.1, ippo 1.7, ppo 2.3, ppo_framestack4 2.7,
#                               bc_ppo 1.5, bc_mappo 1.0, residual 2.3 h)
#   the 3 searches it waits on:  20.4 h at most (ppo 7.1, mappo 5.8, ippo 7.5; 50 unpruned trials of 2M each)
#   the ablation, if run:        17.4 h (24 runs)
#   total:                       43 to 83 core-hours without the ablation, 60 to 100 with it; two
#                                runners (one per core) halve the wall time: 21 to 50 h, in
#                                sessions of 3 h (--max-hours 2.5 each): 9 to 21; then the frontier
#                                (v1: 935 s) and the report.
#
# Seed ranges (experiments/seeds.py): tuning 1000-1999 (the swarm-tune searches only), selection
# 2000-2999 (the kept checkpoint, the stop rule, the choice of the best method), test 10100-10199
# (run once, after every run is finished; no earlier table used these seeds).

reference: potential-field       # the paper's controller, default gains: every ratio is against it

training:
  robot_steps: 40960000          # the cap of every run (robot-steps): 128 x 320,000, a whole number of SB3 rollouts
                                 # (n_steps 128/256/512 x 4 copies x 10 robots) and of BenchMARL batches (6,400 frames x 10)
  seeds: [0, 1, 2, 3, 4]         # five training seeds per method
  eval_every_robot_steps: 1280000  # a checkpoint is scored on the selection seeds every this many robot-steps, and at the end
  stop_rule:                     # eval.stop_rule of every run (training/stopping.py, issue 33 item 5): a run stops once the
    window_fraction: 0.2         # last 20 % of its robot-steps improved its best selection-seed deviation
    min_improvement: 0.05        # by less than 5 % (relative), but not before min_timesteps; else at the cap
    min_timesteps:
      from_scratch: 20480000     # >= 20M robot-steps before the rule may stop a from-scratch method (issue 33 item 5)
      warm_start: 5120000        # a method that starts as the controller (residual, clone) may stop after 5.12M
  # Gradient steps.  Not equal across backends, on purpose: each method trains with the values its
  # declared swarm-tune search chose on the tuning seeds (training/searches/*.yml), and the number
  # of gradient steps per robot-step is among them (SB3: ppo.n_epochs / ppo.batch_size; BenchMARL:
  # experiment.on_policy_n_minibatch_iters / (on_policy_minibatch_size x 10 robots)).  Forcing
  # them equal would override what the tuning found; v1's 12.5x gap came from untuned defaults
  # (SB3 1/128 per robot-step, BenchMARL 1/1600).  Every run's records (hyperparams.yml) give its
  # values, and the report states each method's gradient steps.

tracks:                          # the ideal channel only (issue 33's goal is on four_nodes_10 and dense_20 zero-shot)
  ideal:
    train: {scenario: four_nodes_10, set: {reward_preset: v2}}   # the reward v2 (issue 33 item 1)
    test: [four_nodes_10, square_10, dense_20]

# Hyperparameters: every method trains with the values of a declared swarm-tune search (tuned_from:
# its --out folder, whose best.yml swarm-train --tuned-from reads).  DECISION: the study WAITS on
# the searches; none has run when this file is committed (runs/tune_ppo, runs/tune_mappo,
# runs/tune_ippo are missing), and `swarm-eval study run` skips a method whose best.yml is missing,
# naming the search.  Why wait rather than train on the declared defaults: v1's defaults were set
# for a 1.92M-step budget and are part of the protocol issue 33 found at fault; a 20M+ run on them
# would cost as much as the searches and could not tell a bad method from a badly set one.  The
# searches use the tuning seeds only, so waiting costs machine hours, not seeds.  The SB3 methods
# (ppo, ppo_framestack4, bc_ppo, residual) share the PPO search, bc_mappo the MAPPO one (one
# learner each; a search per variant would multiply their cost): the values were found from scratch.
methods:                         # swarm-train arguments of each method (beyond scenario, budget, seed, stop rule)
  mappo:    {backend: benchmarl, algo: mappo, tuned_from: runs/tune_mappo}   # centralised critic on state()
  ippo:     {backend: benchmarl, algo: ippo, tuned_from: runs/tune_ippo}     # critic on the robot's own observation
  ppo:      {backend: sb3, algo: ppo, tuned_from: runs/tune_ppo}             # shared per-robot policy, from scratch
  ppo_framestack4:                                                           # PPO with memory: the last 4 observations
    {backend: sb3, algo: ppo, policy_memory: "framestack:4", tuned_from: runs/tune_ppo}
  bc_ppo:                        # behaviour cloning of the controller, then PPO fine-tuning (issue 33 item 3)
    backend: sb3
    algo: ppo
    bc_steps: 5000               # Adam steps on the MSE to the controller's actions (and its returns for the critic)
    tuned_from: runs/tune_ppo
    hp: {bc.episodes_per_copy: 4}  # expert data: 4 episodes x 4 copies x 600 steps x 10 robots = 96,000 samples
  bc_mappo:                      # behaviour cloning of the controller into MAPPO's actor, then MAPPO (issue 33 item 3)
    backend: benchmarl
    algo: mappo
    bc_steps: 5000               # Adam steps on the MSE of the actor's deterministic action to the controller's
    tuned_from: runs/tune_mappo  # (training/warm_start.py BENCHMARL_BC: 1 episode x 32 copies = 192,000 samples;
                                 # the critic is not cloned: BenchMARL's MAPPO critic reads the global state)
  residual: {backend: sb3, algo: ppo, residual: true, tuned_from: runs/tune_ppo}   # PPO residual on the controller (bound 0.3)
  # "Memory where it helps": ppo and ppo_framestack4 are both rows; the choice on the selection
  # seeds picks between them like between any methods.  BenchMARL's GRU is in the ablation only.

selection:                       # the checkpoint each run keeps: swarm-train's rule (training/selection.py)
  seeds: {first: 2000, count: 20}  # 20 episodes per evaluation (v1: 10): the stop rule reads them, so less noise

choice:                          # decided on the selection seeds only, before the test set is run (as v1)
  best_method: most_goals_on_selection
  eligible_deviation_ratio: 1.5
  shipped: smallest_checkpoint_key

test:                            # run once, after every run is finished and selected
  seeds: {first: 10100, count: 100}  # 100 paired episodes per scenario, the reference on the same seeds
  scenarios:
    four_nodes_10: {scenario: four_nodes_10}
    square_10: {scenario: square_10}
    dense_20: {scenario: dense_20}
  metrics: [deviation_m, near_misses, collisions, distance_m]
  aggregate: iqm                 # over training seeds: interquartile mean of the per-run ratio to the reference,
  bootstrap_reps: 50000          # 95 % percentile bootstrap over runs (experiments.stats.iqm_ci95)
  goal:                          # issue 33 item 7: IQM ratio to the reference at its default gains, four_nodes_10, at most
    deviation_m: 0.9
    near_misses: 0.7
    collisions: 0.7
    distance_m: 1.05
  zero_shot: dense_20            # trained on four_nodes_10, never on dense_20
  endpoints:                     # the declared endpoints (issue 33 item 7), for the best method (choice above):
    - goal_ratios                # every goal above met on four_nodes_10
    - no_worse_zero_shot         # on dense_20 no metric whose IQM-ratio 95 % interval lies above 1
    - beyond_frontier_both_planes  # some learned method's IQM point beyond the controller's frontier on both planes

frontier:                        # the controller's own trade-off, re-measured on the test seeds above (10100-10199)
  scenario: four_nodes_10
  controllers: [potential-field, potential-field-cautious]
  cruise_speed_mps: [0.06, 0.08, 0.10, 0.13, 0.16]
  clearance_m: [0.09, 0.12, 0.15]

ablation:                        # run only when the endpoints are not all met: which factor limits
  method: ppo                    # the base: SB3 PPO (the fastest backend, and the one with framestack memory)
  seeds: [0, 1, 2]               # three training seeds per cell
  eval_every_robot_steps: 320000 # denser learning curves than the study's (6 points at the smallest budget)
  factors:                       # 2 x 2 x 2 = 8 cells, each run to its budget (no stop rule: the budget is a factor)
    robot_steps: [1920000, 20480000]   # v1's budget against the from-scratch minimum of v2
    reward_preset: [v1, v2]            # v1's reward (a time-integrated slot distance) against v2
    policy_memory: [none, "framestack:4"]
  # Read on the selection seeds only (never the test set): per factor, the difference of the IQM
  # deviation ratio (kept rows) between its two levels, averaged over the other factors, with the
  # learning curves of every cell (evaluations.yml).  Run: swarm-eval study run --spec THIS --ablation --runs runs/study_v2_ablation
