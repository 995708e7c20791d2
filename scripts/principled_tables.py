"""Recompute Cycles' microfacet lookup tables into addon/core/tables/principled_tables.npz.

    .venv/bin/python scripts/principled_tables.py [--samples 128]   # 128^2 samples per cell

Pure NumPy (no Blender); deterministic (stratified samples). See addon/reference/principled_tables.py.
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from devkit.load import load_lucent_core  # noqa: E402


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=128, help="per cell: this squared")
    args = parser.parse_args(argv)
    load_lucent_core()
    from lucent.reference import principled_tables as pt

    start = time.perf_counter()
    data = pt.compute_tables(args.samples)
    pt.TABLE_FILE.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(pt.TABLE_FILE, **{k: v.astype(np.float32) for k, v in data.items()})
    print(f"{pt.TABLE_FILE} in {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main(sys.argv[1:])
