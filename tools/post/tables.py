"""Reading what a run wrote: CSV tables, summary.json, the case as run."""
import csv
import json
import os


def read_csv(path):
    """(header, columns) of a numeric CSV, or (None, None) when it has no data rows."""
    with open(path) as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        return None, None
    head, data = rows[0], [[float(v) for v in r] for r in rows[1:] if r]
    return head, list(zip(*data))


def read_table(path):
    """A CSV with a header as {column: [values]}, or None when it is missing or has no rows."""
    head, cols = read_csv(path) if os.path.exists(path) else (None, None)
    if head is None:
        return None
    return dict(zip(head, cols))


def summary(run):
    path = os.path.join(run, "summary.json")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return json.load(f)


def case(run):
    path = os.path.join(run, "case.yaml")
    if not os.path.exists(path):
        return {}
    import yaml

    with open(path) as f:
        return yaml.safe_load(f) or {}
