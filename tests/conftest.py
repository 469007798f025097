"""Suite-wide set-up: Ray's environment (``training.ray_cluster``) before any test module imports
BenchMARL, which imports Ray, so the suite passes without the variables ``.ci/run`` exports; and
hypothesis derandomized, so every run (CI's on a fresh clone included) draws the same examples:
a property test that fails, fails every time, not on one machine's draw."""

from hypothesis import settings

import training.ray_cluster  # noqa: F401

settings.register_profile("swarm-env", derandomize=True)
settings.load_profile("swarm-env")
