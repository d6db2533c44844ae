"""Reading osgrt-bench's CSV (apps/osgrt-bench/README.md lists the columns)."""

import csv
import math

TEXT_COLUMNS = {"scene", "method", "accel", "options", "view", "cpu", "lp_num_threads",
                "gl_vendor", "gl_renderer", "gl_version"}


def read_rows(path):
    """Rows as dicts; numeric columns as floats (nan where the bench wrote nan)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        for key, value in row.items():
            if key not in TEXT_COLUMNS:
                row[key] = float(value) if value != "nan" else math.nan
    return rows
