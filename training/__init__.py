"""Learning: ``swarm-train`` and what it needs; nothing here evaluates or runs experiments.

``train.py`` is the trainer CLI; ``run_loop.py`` the one run loop of every backend (the run
folder, its records, learning, timing, status) and the ``Backend`` protocol; ``backends.py``
picks the backend: ``sb3_backend.py`` (SB3 PPO on ``sb3_adapter.py``'s ``VecEnv``, one slot per
robot, with its worker processes in ``workers.py``; ``callbacks.py`` the progress bar, team
metrics, periodic checkpoints and checkpoint evaluation; ``warm_start.py`` fine-tuning and
behaviour cloning; ``policies.py`` loads a saved model as a controller), ``rllib_backend.py``
(RLlib PPO, fed by ``rllib_env.py``, the robots as one vector env, and ``rllib_runner.py``;
``ray_cluster.py`` starts or joins Ray) and ``benchmarl_backend.py`` (BenchMARL's algorithms on
the task family of ``benchmarl_tasks.py``; ``benchmarl_policy.py`` loads its policies).
``run_folder.py`` writes and reads (``RunFolder.read``) a run's records; ``selection.py`` is the
checkpoint selection of every backend (the evaluation row, the reference budget, the rule);
``hyperparameters.py`` and ``hyperparams/*.yml`` the hyperparameters; ``residual.py`` the
residual action transform; ``extras.py`` the one error of a missing optional extra;
``supersuit_fixes.py`` SuperSuit's standard route with its traps worked around.  Imports point
down only (training -> baselines -> swarm_env); the evaluation CLIs and experiments live in
``experiments/``.
"""

# Ray reads its environment when it is imported, and BenchMARL imports Ray: set it (token
# authentication off on loopback, no usage stats; the caller's values win) before either can.
from . import ray_cluster  # noqa: E402, F401
