"""Per-frame statistics for scripts: one JSON line per frame in the file $LUCENT_STATS."""

import json
import os

STATS_ENV = "LUCENT_STATS"


def stats_path() -> str | None:
    return os.environ.get(STATS_ENV) or None


def append_stats(record: dict):
    path = stats_path()
    if path:
        with open(path, "a", encoding="utf-8") as f:
            f.write(json.dumps(record) + "\n")
