"""Run a benchmark script against this checkout and another, alternating, paired.

python benchmarks/ab.py benchmarks/disc_pass.py OTHER_CHECKOUT [ROUNDS]

The script is run with ``--json`` in a fresh subprocess per round, once with
this checkout and once with the other on ``PYTHONPATH``, so drift in the
machine's speed hits both alike; the median of each number is printed.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parents[1]


def run(script: Path, tree: Path) -> dict:
    env = {**os.environ, "PYTHONPATH": str(tree)}
    out = subprocess.run(
        [sys.executable, str(script), "--json"], capture_output=True, text=True, env=env, check=True
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def _medians(value):
    if isinstance(value[0], dict):
        return {k: _medians([v[k] for v in value]) for k in value[0]}
    if isinstance(value[0], list):
        return [_medians(list(items)) for items in zip(*value, strict=True)]
    return round(float(np.median(value)), 2)


def compare(script: Path, other: Path, rounds: int = 4) -> dict:
    results: dict[str, list] = {"this": [], "other": []}
    trees = {"this": HERE, "other": other}
    for k in range(rounds):
        # which runs first alternates: the first of two fresh processes runs slower
        # (measured: a plain cold start 5% slower first, whichever tree it is)
        for name in ("this", "other") if k % 2 == 0 else ("other", "this"):
            results[name].append(run(script, trees[name]))
    return {name: _medians(runs) for name, runs in results.items()}


if __name__ == "__main__":
    rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 4
    for name, medians in compare(Path(sys.argv[1]), Path(sys.argv[2]), rounds).items():
        print(name, json.dumps(medians))
