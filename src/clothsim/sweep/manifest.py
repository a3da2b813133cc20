"""runs.csv: one row per finished run, its axis values, status and measurements."""

import csv
from pathlib import Path

from clothsim.io.atomic import atomic_write

FIXED_COLUMNS = ("status", "exit", "wall_seconds")


def manifest_rows(records: list[dict], keys: list[str]) -> tuple[list[str], list[dict]]:
    """The manifest's columns (``run``, the axis keys, status, exit, wall_seconds, then every measurement in
    the order first seen) and its rows, sorted by run."""
    measured: dict[str, None] = {}
    for record in records:
        measured.update(dict.fromkeys(record["measurements"]))
    columns = ["run", *keys, *FIXED_COLUMNS, *measured]
    rows = []
    for record in sorted(records, key=lambda r: r["run"]):
        row = {"run": record["run"], **record["values"], **{c: record[c] for c in FIXED_COLUMNS}}
        rows.append({**row, **record["measurements"]})
    return columns, rows


def write_manifest(path: Path, records: list[dict], keys: list[str]) -> None:
    """Write runs.csv atomically: a reader sees the previous manifest or this one, never half of one."""
    columns, rows = manifest_rows(records, keys)
    with atomic_write(path, "w") as stream:
        writer = csv.DictWriter(stream, fieldnames=columns, restval="", lineterminator="\n")
        writer.writeheader()
        for row in rows:
            writer.writerow(row)
