"""The tracking experiment (``swarm-tracking``): trajectories under parametric uncertainty and disturbances.

The paper (section 2.4, eqs. 12-15) claims that its adaptive low level (RLS estimates, a
Lyapunov adaptive gain and a sliding-mode term) keeps "tracking errors within 5 % of the
desired trajectory" under "parametric uncertainties of up to 20 %" and "external disturbances
with magnitudes up to 30 % of the control input".  This experiment measures that claim in the
dynamic motion model of the environment (``dynamics="dynamic"``: wheel forces, per-episode true
mass / inertia / drag drawn as nominal x U[1 - u, 1 + u], disturbances up to ``d`` x the
characteristic input; see :mod:`swarm_env.lowlevel`).

Usage::

    swarm-tracking --json tracking.json [--episodes 20] [--formation-episodes 10] [--workers 2]

Trajectories
------------
===============  ================================================================================
name             what is tracked
===============  ================================================================================
``circle``       one robot, circle of radius 0.5 m about the arena centre (1.6, 1.0), counter-
                 clockwise at 0.1 m/s (period 31.4 s), starting at its bottom point
``figure_eight`` one robot, lemniscate of Gerono ``x = c_x + A sin(w t)``, ``y = c_y + (A / 2)
                 sin(2 w t)`` with half-width A = 0.5 m and period 30 s (speed 0.07-0.15 m/s,
                 curvature up to 2 1/m at the lobe tips), starting at the crossing point
``formation``    the ``moving_four_nodes_10`` preset: 10 robots in 4 nodes whose beacons move at
                 0.03 m/s round a 12-gon of circumradius 0.35 m, driven by the paper's controller
                 ``baselines.REGISTRY["potential-field"]`` on the env's noisy observations (with
                 the preset's alternating activation); if that controller is not registered, by
                 :class:`~baselines.tracking.SlotPursuit` on true positions (the JSON names the
                 one used)
===============  ================================================================================

Single-robot runs are *low-level* experiments: an outer trajectory-tracking law -- Kanayama et
al. (1990), :func:`baselines.tracking.kanayama` -- reads the robot's **true** pose
(``env.positions_m``, ``env.headings_rad``; no sensor noise) and turns the pose error into ``(v, omega)`` commands,
sent to the env as normalised actions; the low level under test tracks those commands with the
wheel forces.  The robot spawns within 2 cm of the reference's start point with a uniformly
random heading, so the first seconds are a transient (turning around, RLS and adaptive gain
converging), excluded by the settling window.

Error measure and characteristic length
---------------------------------------
Tracking error at sample ``k`` (time ``t_k = k dt``, after each env step): the distance between
the robot and the reference *point* at the same time, ``||p(t_k) - p_ref(t_k)||`` (time-indexed
tracking, so lag along the path counts).  For the formation: the mean over robots of the distance
to the own moving slot, :func:`swarm_env.metrics.formation_tracking_error_series` (= ``metrics.deviation_series`` on (T, N, 2)
slots).  Per episode the score is the RMS over the samples after the settling window, and

    ``error_pct = 100 x RMS / L``

with ``L`` the *characteristic length* of the trajectory: the half-width of the path a robot is
asked to follow -- the radius 0.5 m of the circle, the half-width A = 0.5 m of the figure-eight
(each lobe is 0.5 m wide), and the circumradius 0.35 m of the 12-gon every slot of the formation
moves on.  (The formation spacing, 0.30 m, would give values 0.35 / 0.30 = 1.17 times larger;
``error_m`` in the JSON holds the absolute figure for any other normalisation.)  Also reported:
``contour_pct`` (single robot: RMS distance to the nearest point of the path, i.e. the lag along
the path removed), ``max_error_pct`` (largest error after settling) and ``within_5pct`` (the
fraction of episodes whose ``error_pct`` is below 5).  ``ratio_to_nominal`` is the per-seed ratio
of a low level's RMS error to the nominal low level's on the same seed (same plant draw, same
disturbance, same start: seeds are paired over low levels and over the grid).

Grid: uncertainty u in {0, 0.1, 0.2} x disturbance d in {0, 0.15, 0.3} x low level in {nominal,
nominal+adaptive, adaptive}; seed ``--seed + k`` for episode k; 20 seeds per single-robot cell
and 10 per formation cell (a formation episode costs about 3.5 single-robot ones; 10 keep the
whole run near 1,000 CPU-seconds).  Episodes: single robot 40 s with the first 10 s left out
(30 s scored, one period of the figure-eight, 95 % of a circle lap); formation 60 s with the
first 30 s left out (the robots start scattered over the arena and the paper's controller with
alternating activation needs about 30 s to gather).  Extras (``--no-extras`` drops them):

- ``kinematic_rows``: every trajectory in the ideal kinematic motion model (the floor no low
  level can beat);
- ``sensitivity_rows``: the single-robot trajectories with a softer outer law
  (:data:`.episodes.SOFT_GAINS`), kinematic and the three low levels at the worst cell u = 0.2,
  d = 0.3: how much of the result is owed to the outer loop;
- ``formation_variant_rows``: the same for the formation driven by the paper's controller with
  ``activation="alternating"`` in each ``inactive_mode`` (``scale``, ``hold``, ``turn_only``:
  :data:`.grid.INACTIVE_MODES`) and with ``activation="simultaneous"``, and by
  :class:`~baselines.tracking.SlotPursuit` (true positions, simultaneous): which part of the
  formation error is the low level's;
- ``feedforward_rows``: for each potential-field variant at u = 0.2, d = 0.3, the controller
  without its slot-velocity feed-forward (``feedforward_gain`` 0: the controller before it was
  added) and with the beacons held at their start points (the error floor of the same
  controller in the same window: gathering from the spawn and sensor noise, nothing to track).

Seeds: the default ``--seed 0`` is the historical one; the feed-forward rows reported in
docs/results.md use ``--seed 10000`` (the test range; the feed-forward was tuned on seeds 1000+).

Every figure: mean and 95 % Student-t interval over seeds (:func:`experiments.stats.stat`);
rows also hold the median and the per-seed values.  ``meta.provenance`` records the git commit
and hashes of the formation controller's sources.

Modules: :mod:`.references` (the reference trajectories and their characteristic lengths),
:mod:`.episodes` (configs and one episode of each kind, with its score), :mod:`.grid` (the jobs of
the grid, their aggregation into rows, the table) and :mod:`.cli` (``swarm-tracking``).  The outer
laws are controllers: :mod:`baselines.tracking`.  Jobs run through :mod:`experiments.jobs`.
"""
