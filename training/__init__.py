"""Learning: ``swarm-train`` and what it needs; nothing here evaluates or runs experiments.

``train.py`` is the trainer CLI, read top to bottom.  ``sb3_adapter.py`` is the SB3 ``VecEnv``
over the engine (one slot per robot), with its worker processes in ``workers.py``;
``residual.py`` the residual action transform; ``callbacks.py`` the progress bar, team metrics
and checkpoint evaluation; ``run_folder.py`` the records of a run; ``hyperparameters.py`` and
``hyperparams/ppo.yml`` the hyperparameters; ``warm_start.py`` fine-tuning and behaviour
cloning; ``policies.py`` loads a saved model as a controller; ``supersuit_fixes.py`` is
SuperSuit's standard route with its traps worked around.  ``swarm-train --backend`` picks the
learning library (``backends.py``): ``rllib_backend.py`` (RLlib PPO, fed by ``rllib_env.py``,
the robots as one vector env, and ``rllib_runner.py``; ``ray_cluster.py`` starts or joins Ray)
and ``benchmarl_backend.py`` (BenchMARL's algorithms on the task family of
``benchmarl_tasks.py``), beside SB3; each needs its optional extra.  Imports point down only
(training -> baselines -> swarm_env); the evaluation CLIs and experiments live in ``experiments/``.
``selection.py`` is the checkpoint selection of both SB3 (``callbacks.py``) and BenchMARL
(``benchmarl_callbacks.py``): the evaluation row, the reference budget, the rule.
"""

# Ray reads its environment when it is imported, and BenchMARL imports Ray: set it (token
# authentication off on loopback, no usage stats; the caller's values win) before either can.
from . import ray_cluster  # noqa: E402, F401
