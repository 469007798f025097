"""Experiments: what is measured with the environment, its controllers and its learned policies.

Here live the evaluation CLI ``swarm-eval`` (:mod:`experiments.evaluate`), the paper reproduction
``swarm-eval paper`` (:mod:`experiments.paper`), the trajectory-tracking experiment
``swarm-tracking`` (:mod:`experiments.tracking`), the figures (:mod:`experiments.plots`), and what
they share: policy specs and episodes of them (:mod:`experiments.policies`), scenario configs
with overrides (:mod:`experiments.configs`), the job runner (:mod:`experiments.jobs`), cross-seed
statistics (:mod:`experiments.stats`) and output checks, JSON and provenance
(:mod:`experiments.outputs`).

Not here: the environment and the episode recorder (``swarm_env``, with
:mod:`swarm_env.episodes`), the scripted controllers and tracking laws (``baselines``), and
learning (``training``: ``swarm-train``, the SB3 adapter, the PPO policy loader).  This package is
the top layer: it imports those three, none of them imports it.
"""
