# The communication study (issue 34 item 5): does a learned message over the radio help, how does
# its benefit fall with channel load, and does alternating activation help robots that talk?
# (swarm-eval study --study experiments/grids/communication.yml; runs: swarm-eval study run).
# DECLARED BEFORE ANY OF ITS RESULTS: no run of this file has been trained when it is committed.
# Nothing below changes after a result is seen (a changed study is a new file with a new name).
#
# Task: hidden_beacons_10 (swarm_env/scenarios.py; docs/messages.md): four_nodes_10 in which only
# the first robot of each node hears its beacon; the other six (type "unaware",
# beacon_rx_range_m = 0) can learn where their slots are only from their neighbours. The paper's
# controller cannot use a neighbour's knowledge: on the ideal channel it settles in 0 of 6 tuning
# episodes (1000-1005) at 0.32 m deviation, against 5 of 6 at 0.04 m on four_nodes_10.
#
# Factors: message_dim 0 (no messages: the observation alone) against 4 (four values in [-1, 1]
# carried in each robot's radio packets, docs/messages.md) x three channels x two schedules:
#   ideal     every listed link delivers every step (no slots, no collisions)
#   aloha20   shared channel, ALOHA, 20 slots per step: low load
#   aloha3    shared channel, ALOHA, 3 slots per step: saturated
#   alt       alternating activation (the preset's timer), inactive robots at a quarter command
#             and 2.5 Hz packets (mechanisms v1/v2's paying case)
#   sim       simultaneous activation, every robot at 10 Hz
# Channel load (transmitters per slot within the interference range; experiments.mechanisms_v2,
# channel_load; mechanisms v2's rule: saturated at >= 4, near-saturated at >= 2):
#   aloha20: alt 0.42, sim 0.70 (unsaturated)   aloha3: alt 2.79 (near-saturated), sim 4.67 (saturated)
# (PYTHONPATH=. python -c "from experiments.configs import build_config; from
#  experiments.mechanisms_v2 import config_channel_load; ..." on each track's train config.)
#
# Tiers (the issue: "if the budget cannot hold all 60 runs, declare the subset first: the ideal
# and the saturated channel under alternation come first"): the runner trains track by track in
# this file's order, so the FIRST TIER is the first four tracks (ideal and aloha3 under
# alternation, with and without messages: 20 runs); the SECOND TIER the other eight (40 runs).
# A report on the first tier alone answers the first-tier comparisons below and says that the
# second tier has not run.
#
# Budget and reward as learning v2 (study_v2.yml) declares them: reward_preset v2, a cap of
# 40,960,000 robot-steps, the stop rule (training.stop_rule below: no stop before 20,480,000
# robot-steps, from scratch), a checkpoint scored on the selection seeds every 1,280,000
# robot-steps; MAPPO with the values of the declared swarm-tune search runs/tune_mappo (the one
# study v2 waits on: the study waits on it too, and `swarm-eval study run` names it while it is
# missing). Seeds: training 0-4; selection 2000-2019; test once on 10300-10399 (unused by any
# earlier table), 100 paired episodes per run and for the reference.
#
# MACHINE HOURS (declared up front), measured 2026-12-25 03:30 on this 2-core machine (load 3-7)
# with whole swarm-train loops of 256,000 robot-steps, BenchMARL MAPPO, --torch-threads 1, on
# hidden_beacons_10 with reward v2 (/usr/bin/time, user + system CPU s, start-up and one
# evaluation included, so an upper bound per robot-step):
#   ideal msg0 28.1, ideal msg4 26.2, aloha3 alt msg4 29.8, aloha3 sim msg4 28.4 CPU-s
# that is about 115 CPU-s per million robot-steps (messages and the shared channel cost at most
# 1.1x here). Per run: 20.48M x 115 s = 0.65 h at the stop rule's minimum, 1.31 h at the cap,
# plus up to 32 checkpoint evaluations of 20 episodes (about 0.05 h): 0.7-1.35 core-hours.
#   first tier (20 runs): 14-27 core-hours; all 60 runs: 42-81 core-hours; the test set
#   (12 tracks x (5 runs + the reference) x 100 episodes): about 2 core-hours; plus the MAPPO
#   search it shares with study v2 (about 7 core-hours, training/searches/mappo.yml).
# Two runners (`swarm-eval study run` twice) share a 2-core machine's wall clock: the first tier
# takes 7-14 h of wall time, 3-5 sessions of 3 h; all 60 runs 21-41 h.
#
# Run (resumable across sessions; each finished run's records committed as it finishes):
#   nice -n 10 swarm-eval study run --spec experiments/grids/communication.yml --runs runs/communication --commit --max-hours 2.5

reference: potential-field       # the paper's controller, default gains (no messages: it has no message input)

machine_hours: 81                # all 60 runs at the cap (the first tier: 27), core-hours; see above

training:
  robot_steps: 40960000          # the cap, as study v2
  seeds: [0, 1, 2, 3, 4]         # five training seeds per track
  eval_every_robot_steps: 1280000
  stop_rule:                     # study v2's rule (training/stopping.py)
    window_fraction: 0.2
    min_improvement: 0.05
    min_timesteps:
      from_scratch: 20480000
      warm_start: 5120000        # unused here (MAPPO from scratch); the loader asks for both

tracks:                          # training config and test scenario of each cell, in training order (tiers above)
  ideal_alt_msg0:    # load ideal; first tier
    train: {scenario: hidden_beacons_10, set: {reward_preset: v2, activation: alternating, inactive_mode: scale, inactive_command_scale: 0.25, radio_inactive_tx_hz: 2.5, message_dim: 0}}
    test: [ideal_alt_msg0]
  ideal_alt_msg4:    # load ideal; first tier
    train: {scenario: hidden_beacons_10, set: {reward_preset: v2, activation: alternating, inactive_mode: scale, inactive_command_scale: 0.25, radio_inactive_tx_hz: 2.5, message_dim: 4}}
    test: [ideal_alt_msg4]
  aloha3_alt_msg0:    # load 2.79; first tier
    train: {scenario: hidden_beacons_10, set: {reward_preset: v2, radio_mac: aloha, radio_slots_per_step: 3, activation: alternating, inactive_mode: scale, inactive_command_scale: 0.25, radio_inactive_tx_hz: 2.5, message_dim: 0}}
    test: [aloha3_alt_msg0]
  aloha3_alt_msg4:    # load 2.79; first tier
    train: {scenario: hidden_beacons_10, set: {reward_preset: v2, radio_mac: aloha, radio_slots_per_step: 3, activation: alternating, inactive_mode: scale, inactive_command_scale: 0.25, radio_inactive_tx_hz: 2.5, message_dim: 4}}
    test: [aloha3_alt_msg4]
  aloha20_alt_msg0:    # load 0.42; second tier
    train: {scenario: hidden_beacons_10, set: {reward_preset: v2, radio_mac: aloha, radio_slots_per_step: 20, activation: alternating, inactive_mode: scale, inactive_command_scale: 0.25, radio_inactive_tx_hz: 2.5, message_dim: 0}}
    test: [aloha20_alt_msg0]
  aloha20_alt_msg4:    # load 0.42; second tier
    train: {scenario: hidden_beacons_10, set: {reward_preset: v2, radio_mac: aloha, radio_slots_per_step: 20, activation: alternating, inactive_mode: scale, inactive_command_scale: 0.25, radio_inactive_tx_hz: 2.5, message_dim: 4}}
    test: [aloha20_alt_msg4]
  ideal_sim_msg0:    # load ideal; second tier
    train: {scenario: hidden_beacons_10, set: {reward_preset: v2, activation: simultaneous, message_dim: 0}}
    test: [ideal_sim_msg0]
  ideal_sim_msg4:    # load ideal; second tier
    train: {scenario: hidden_beacons_10, set: {reward_preset: v2, activation: simultaneous, message_dim: 4}}
    test: [ideal_sim_msg4]
  aloha3_sim_msg0:    # load 4.67; second tier
    train: {scenario: hidden_beacons_10, set: {reward_preset: v2, radio_mac: aloha, radio_slots_per_step: 3, activation: simultaneous, message_dim: 0}}
    test: [aloha3_sim_msg0]
  aloha3_sim_msg4:    # load 4.67; second tier
    train: {scenario: hidden_beacons_10, set: {reward_preset: v2, radio_mac: aloha, radio_slots_per_step: 3, activation: simultaneous, message_dim: 4}}
    test: [aloha3_sim_msg4]
  aloha20_sim_msg0:    # load 0.70; second tier
    train: {scenario: hidden_beacons_10, set: {reward_preset: v2, radio_mac: aloha, radio_slots_per_step: 20, activation: simultaneous, message_dim: 0}}
    test: [aloha20_sim_msg0]
  aloha20_sim_msg4:    # load 0.70; second tier
    train: {scenario: hidden_beacons_10, set: {reward_preset: v2, radio_mac: aloha, radio_slots_per_step: 20, activation: simultaneous, message_dim: 4}}
    test: [aloha20_sim_msg4]

methods:
  mappo: {backend: benchmarl, algo: mappo, tuned_from: runs/tune_mappo}   # centralised critic, as study v2

selection:
  seeds: {first: 2000, count: 20}

choice:                          # as study v2 (the study's loader needs it; this study ships no model)
  best_method: most_goals_on_selection
  eligible_deviation_ratio: 1.5
  shipped: smallest_checkpoint_key

test:
  seeds: {first: 10300, count: 100}
  scenarios:                     # each track's own config (the message size and the channel the model was trained on)
    ideal_alt_msg0: {scenario: hidden_beacons_10, set: {activation: alternating, inactive_mode: scale, inactive_command_scale: 0.25, radio_inactive_tx_hz: 2.5, message_dim: 0}}
    ideal_alt_msg4: {scenario: hidden_beacons_10, set: {activation: alternating, inactive_mode: scale, inactive_command_scale: 0.25, radio_inactive_tx_hz: 2.5, message_dim: 4}}
    aloha3_alt_msg0: {scenario: hidden_beacons_10, set: {radio_mac: aloha, radio_slots_per_step: 3, activation: alternating, inactive_mode: scale, inactive_command_scale: 0.25, radio_inactive_tx_hz: 2.5, message_dim: 0}}
    aloha3_alt_msg4: {scenario: hidden_beacons_10, set: {radio_mac: aloha, radio_slots_per_step: 3, activation: alternating, inactive_mode: scale, inactive_command_scale: 0.25, radio_inactive_tx_hz: 2.5, message_dim: 4}}
    aloha20_alt_msg0: {scenario: hidden_beacons_10, set: {radio_mac: aloha, radio_slots_per_step: 20, activation: alternating, inactive_mode: scale, inactive_command_scale: 0.25, radio_inactive_tx_hz: 2.5, message_dim: 0}}
    aloha20_alt_msg4: {scenario: hidden_beacons_10, set: {radio_mac: aloha, radio_slots_per_step: 20, activation: alternating, inactive_mode: scale, inactive_command_scale: 0.25, radio_inactive_tx_hz: 2.5, message_dim: 4}}
    ideal_sim_msg0: {scenario: hidden_beacons_10, set: {activation: simultaneous, message_dim: 0}}
    ideal_sim_msg4: {scenario: hidden_beacons_10, set: {activation: simultaneous, message_dim: 4}}
    aloha3_sim_msg0: {scenario: hidden_beacons_10, set: {radio_mac: aloha, radio_slots_per_step: 3, activation: simultaneous, message_dim: 0}}
    aloha3_sim_msg4: {scenario: hidden_beacons_10, set: {radio_mac: aloha, radio_slots_per_step: 3, activation: simultaneous, message_dim: 4}}
    aloha20_sim_msg0: {scenario: hidden_beacons_10, set: {radio_mac: aloha, radio_slots_per_step: 20, activation: simultaneous, message_dim: 0}}
    aloha20_sim_msg4: {scenario: hidden_beacons_10, set: {radio_mac: aloha, radio_slots_per_step: 20, activation: simultaneous, message_dim: 4}}

  metrics: [deviation_m, near_misses, collisions, distance_m]
  aggregate: iqm                 # over the 5 training seeds: interquartile mean, 95 % percentile bootstrap over runs
  bootstrap_reps: 50000
  goal:                          # study v2's goal, as a bar (IQM ratio to the reference on each track's own config)
    deviation_m: 0.9
    near_misses: 0.7
    collisions: 0.7
    distance_m: 1.05

comparisons:                     # the declared tests; each on each primary endpoint is one test of the family
  endpoints:                     # primary, per run (the mean over its 100 test episodes), smaller is better
    - deviation_opt_m            # final deviation under the optimal assignment, m: an unaware robot cannot know which
                                 # of its node's slots is its own, only where the node is
    - deviation_m                # final deviation under the preset's index assignment, m
    - collisions                 # contacts per episode
    - near_misses                # near-miss events per episode
  secondary: [success, distance_m, energy_j]   # reported with intervals, not in the family
  statistic: >-
    the difference of the two tracks' means over runs, 5 against 5 and unpaired (different training
    seeds train different policies), its 95 % percentile bootstrap interval over runs
    (experiments.stats) and its two-sided bootstrap p-value
  computed:                      # how each declared test is computed, exactly (declared before any result, as
                                 # the rest of this section: experiments/study/communication_report.py)
    per_run: mean over the run's 100 test episodes of the endpoint (one number per training seed)
    difference: compared - baseline, of the plain means over the 5 runs of each track (every primary
                endpoint is smaller-is-better, so a negative difference favours compared)
    interval: >-
      95 % percentile bootstrap of that difference, the runs of each track resampled with replacement
      independently of the other's (scipy.stats.bootstrap, paired=False), test.bootstrap_reps resamples
      from np.random.default_rng(experiments.stats.BOOTSTRAP_SEED)
    p_value: >-
      two-sided: 2 x min(share of resampled differences <= 0, share >= 0), at most 1, from the same
      resamples (experiments.stats.unpaired_bootstrap_difference); every run of both tracks equal gives
      1 when the difference is 0, else 0
    better: a test "favours compared" when it survives BH with a negative difference, "favours baseline"
            when it survives BH with a positive one; otherwise no difference is claimed
  tiers:                         # a tier is run when every run of its tracks is complete; the tests of a tier
    first: [ideal_alt_msg0, ideal_alt_msg4, aloha3_alt_msg0, aloha3_alt_msg4]    # not run are not computed
    second: [aloha20_alt_msg0, aloha20_alt_msg4, ideal_sim_msg0, ideal_sim_msg4,  # (and leave the family)
             aloha3_sim_msg0, aloha3_sim_msg4, aloha20_sim_msg0, aloha20_sim_msg4]
  first_tier:                    # answered as soon as the first four tracks have run
    - {compared: ideal_alt_msg4, baseline: ideal_alt_msg0}      # does a message help where nothing is lost?
    - {compared: aloha3_alt_msg4, baseline: aloha3_alt_msg0}    # ... on the saturated channel?
    - {compared: aloha3_alt_msg4, baseline: ideal_alt_msg4}     # what the saturated channel costs talking robots
  second_tier:
    - {compared: aloha20_alt_msg4, baseline: aloha20_alt_msg0}
    - {compared: ideal_sim_msg4, baseline: ideal_sim_msg0}
    - {compared: aloha20_sim_msg4, baseline: aloha20_sim_msg0}
    - {compared: aloha3_sim_msg4, baseline: aloha3_sim_msg0}
    - {compared: aloha3_alt_msg4, baseline: aloha3_sim_msg4}    # does alternating activation help talking robots (saturated)?
    - {compared: aloha20_alt_msg4, baseline: aloha20_sim_msg4}  # ... at low load?
  benefit_of_communication:      # the figure: msg0 - msg4 of deviation_opt_m (IQM, bootstrap interval) against each
    x: channel load              # track's channel load (ideal at 0), one line per schedule
    endpoint: deviation_opt_m    # the figure's y; the report gives the benefit on every primary endpoint too
    statistic: >-
      IQM over the 5 msg0 runs minus IQM over the 5 msg4 runs of the same channel and schedule (positive:
      the message helps; the IQM is scipy.stats.trim_mean(x, 0.25), with 5 runs the mean of the middle 3),
      95 % percentile bootstrap, each track's runs resampled independently, test.bootstrap_reps resamples
      from np.random.default_rng(experiments.stats.IQM_BOOTSTRAP_SEED); descriptive, not in the family
    loads:                       # the x of each channel and schedule, transmitters per slot within the interference
      ideal_alt: 0.0             # range (experiments.mechanisms_v2.config_channel_load; the ideal channel at 0);
      aloha20_alt: 0.42          # the report computes them from the tracks' configs and refuses a file whose
      aloha3_alt: 2.79           # stated loads differ from them by more than 0.005
      ideal_sim: 0.0
      aloha20_sim: 0.70
      aloha3_sim: 4.67
  multiplicity:
    method: benjamini-hochberg   # experiments.stats.benjamini_hochberg, q = 0.05, over every declared test of the tiers run
    q: 0.05                      # (first tier alone: 3 x 4 = 12 tests; both tiers: 9 x 4 = 36)
  verdict: >-
    a difference is claimed only where it survives BH; "alternating activation helps talking robots"
    needs aloha3_alt_msg4 better than aloha3_sim_msg4 on deviation_opt_m, surviving BH, and no
    endpoint worse
  verdict_rule:                  # the same rule, spelled out for the code: "yes" when the test of compared
    compared: aloha3_alt_msg4    # aloha3_alt_msg4 against baseline aloha3_sim_msg4 favours compared on
    baseline: aloha3_sim_msg4    # deviation_opt_m (BH) and favours baseline on no primary endpoint (BH); "no"
    endpoint: deviation_opt_m    # otherwise; "not run" while the second tier is not

frontier:                        # the reference's trade-off on the task (ideal channel), on the test seeds above
  scenario: hidden_beacons_10
  controllers: [potential-field]
  cruise_speed_mps: [0.06, 0.10, 0.16]
  clearance_m: [0.09, 0.15]
