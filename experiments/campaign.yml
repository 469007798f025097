# The declared long runs, in order of priority, for tools/campaign.py: every session starts them with
#   python tools/campaign.py experiments/campaign.yml --until HH:MM      (the session's end less ~40 min)
# and each lane (one per core) runs the first item that is free, with --max-hours set to the hours
# left; each item commits what it finished and resumes from what is committed (docs/training.md,
# "Running the long studies across sessions").  Why this order: the PPO search holds up four of
# study v2's seven methods (ppo, ppo_framestack4, bc_ppo, residual) and the IPPO search one; study
# v2 (issue 33) comes before the communication (issue 34) and heterogeneous (issue 35) studies,
# whose questions build on its protocol.  A study runner is `parallel`: its runs are claimed one
# by one, so both lanes may run it (a search is not: one process per Optuna study here).
items:
  - name: tune_ppo
    command: swarm-tune training/searches/ppo.yml --out runs/tune_ppo --commit --no-progress
  - name: study_v2
    command: swarm-eval study run --spec experiments/grids/study_v2.yml --runs runs/study_v2 --commit --carry-over --no-progress
    parallel: true
  - name: tune_ippo
    command: swarm-tune training/searches/ippo.yml --out runs/tune_ippo --commit --no-progress
  - name: communication
    command: swarm-eval study run --spec experiments/grids/communication.yml --runs runs/communication --commit --carry-over --no-progress
    parallel: true
  - name: hetero_v1
    command: swarm-eval study run --spec experiments/grids/hetero_v1.yml --runs runs/hetero_v1 --commit --carry-over --no-progress
    parallel: true
idle_s: 60          # an item that ends within a minute had nothing to do (done, or waiting on a search)
min_hours: 0.25     # no item starts with less than a quarter hour left
nice: 10
