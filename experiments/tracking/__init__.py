"""The tracking experiment (``swarm-tracking``): trajectories under parametric uncertainty and disturbances.

Measures the paper's claim (section 2.4, eqs. 12-15) that its adaptive low level keeps tracking
errors within 5 % of the desired trajectory under 20 % parametric uncertainty and disturbances
of 30 % of the control input, in the dynamic motion model (:mod:`swarm_env.lowlevel`)::

    swarm-tracking --json tracking.json [--episodes 20] [--formation-episodes 10] [--workers 2]

Trajectories ``circle`` and ``figure_eight`` (one robot, an outer Kanayama law on the true pose)
and ``formation`` (``moving_four_nodes_10`` under the paper's controller), over the grid
uncertainty u x disturbance d x low level; per episode ``error_pct = 100 x RMS / L`` (RMS error
after the settling window, m; ``L`` the trajectory's characteristic length, m), each figure a
mean and 95 % Student-t interval over seeds.  The trajectories, the error measure, the grid, the
extra rows and the seeds are defined in docs/lowlevel.md, "The tracking experiment".

Modules: :mod:`.references` (the reference trajectories and their characteristic lengths),
:mod:`.episodes` (configs and one episode of each kind, with its score), :mod:`.grid` (the jobs of
the grid, their aggregation into rows, the table), :mod:`.cli` (``swarm-tracking``), :mod:`.budget`
(the moving formation's error budget, by ablation) and :mod:`.tune` (the declared search for a
moving-formation setting).  The outer
laws are controllers: :mod:`baselines.tracking`.  Jobs run through :mod:`experiments.jobs`.
"""
