"""Does a numba kernel compute numpy's float64 functions bit for bit on this machine?

A compiled kernel (numba) for the sensing stage could only replace numpy there if it kept every
trajectory bit for bit.  numpy dispatches its float64 ufuncs to SIMD code chosen per CPU
(``np.show_runtime()``), numba calls libm: this counts, over a million random arguments in the
ranges the sensors see, how many results of each function differ.  Needs numba (not a project
dependency; ``--numba-path`` adds a folder it was installed into, e.g. with
``pip install --target``).  Usage::

    python tools/numba_bit_check.py --numba-path /tmp/nb
"""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--numba-path", help="a folder holding numba (appended to sys.path)")
    parser.add_argument("--size", type=int, default=1_000_000, help="random arguments per function")
    args = parser.parse_args(argv)
    if args.numba_path:
        sys.path.append(args.numba_path)  # after the venv's numpy
    try:
        import numba
    except ImportError:
        raise SystemExit("numba is not installed: give --numba-path") from None

    def kernel(function, arity):
        if arity == 1:
            @numba.njit
            def apply(x, y, out):
                for i in range(x.size):
                    out[i] = function(x[i])
        else:
            @numba.njit
            def apply(x, y, out):
                for i in range(x.size):
                    out[i] = function(y[i], x[i])
        return apply

    rng = np.random.default_rng(0)
    angle = rng.uniform(-2 * math.pi, 2 * math.pi, args.size)
    other = rng.uniform(-3.0, 3.0, args.size)
    positive = rng.uniform(0.01, 5.0, args.size)
    cases = [
        ("sin", math.sin, 1, angle, np.sin(angle)),
        ("cos", math.cos, 1, angle, np.cos(angle)),
        ("sqrt", math.sqrt, 1, positive, np.sqrt(positive)),
        ("exp (eq. 2)", math.exp, 1, angle, np.exp(angle)),
        ("log10 (path loss)", math.log10, 1, positive, np.log10(positive)),
        ("arctan2 (bearings)", math.atan2, 2, angle, np.arctan2(other, angle)),
        ("hypot (abs of a complex link)", math.hypot, 2, angle, np.abs(angle + 1j * other)),
    ]
    print(f"numba {numba.__version__}, numpy {np.__version__}")
    for name, function, arity, x, expected in cases:
        out = np.empty_like(x)
        kernel(function, arity)(x, other, out)
        print(f"{name:32s} {np.count_nonzero(out != expected):8d} of {x.size} differ")


if __name__ == "__main__":
    main()
