"""Suite-wide set-up: Ray's environment (``training.ray_cluster``) before any test module imports
BenchMARL, which imports Ray, so the suite passes without the variables ``.ci/run`` exports."""

import training.ray_cluster  # noqa: F401
