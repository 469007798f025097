"""Joining or starting Ray, the same way for every user in the project (the RLlib backend and
the experiment sweeps).

``address`` is ``None`` or ``"local"``: start a Ray instance for this process on loopback
(127.0.0.1, no dashboard, no usage stats; it ends with the process or ``ray.shutdown()``);
``"auto"`` or ``"HOST:PORT"``: join that cluster (``ray start --head`` on the head node).  Ray
2.61 turns token authentication on by default; the instances started here and the clusters of
the docs (``RAY_AUTH_MODE=disabled ray start --head ...``) run without it, so this module sets
``RAY_AUTH_MODE=disabled`` unless the caller's environment says otherwise.  The variables are
read when Ray is imported, so importing this module sets them (:func:`prepare_environment`):
import it before ``ray``.
"""

from __future__ import annotations

import os

__all__ = ["LOCAL", "init_ray", "prepare_environment"]

LOCAL = "local"
_ENVIRONMENT = {"RAY_USAGE_STATS_ENABLED": "0", "RAY_AUTH_MODE": "disabled", "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0"}


def prepare_environment() -> None:
    """Ray's environment variables for these machines (kept where the caller set them)."""
    for key, value in _ENVIRONMENT.items():
        os.environ.setdefault(key, value)


def init_ray(address: str | None, num_cpus: int | None = None) -> bool:
    """Start (``None``/``"local"``) or join (``"auto"``, ``"HOST:PORT"``) Ray; returns whether
    this call initialised Ray (False if this process already had it)."""
    prepare_environment()
    from .extras import require_extra

    require_extra("Ray", "rllib", "ray")
    import ray
    if ray.is_initialized():
        return False
    if address in (None, LOCAL):
        # address "local": a new instance even when another process's `ray start` cluster runs on
        # this machine (ray.init() without an address would join that one)
        ray.init(address=LOCAL, num_cpus=num_cpus, include_dashboard=False, _node_ip_address="127.0.0.1", log_to_driver=False,
                 configure_logging=False)
    else:
        ray.init(address=address, log_to_driver=False, configure_logging=False)
    return True


prepare_environment()
