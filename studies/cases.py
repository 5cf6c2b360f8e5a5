"""Case tables: one row per case, the column ``case`` (its id), FMI parameter names with their
values (an empty cell keeps the FMU's default) and optionally ``stop_time`` (s; default: the
layout length over the speed, of the values as set).

``python -m studies.cases paper`` prints the paper's 48 study cases (the same ids and values as
``fmu_build cases --list`` / ``fmu_build/src/cases.rs``); ``studies/cases/paper.csv`` is its
output.
"""

import csv
import math
import pathlib
import sys

try:  # Python >= 3.11
    import tomllib
except ImportError:  # pragma: no cover
    tomllib = None

#: The five layout sections scaled by ``--length-scale``.
LAYOUT = (
    "track.layout.tangent_in",
    "track.layout.transition_in",
    "track.layout.circular",
    "track.layout.transition_out",
    "track.layout.tangent_out",
)

PAPER_COLUMNS = (
    "case",
    "track.curve.radius",
    "track.curve.superelevation",
    "track.layout.circular",
    "vehicle.speed",
    "track.flexible",
    "wear.update_strategy",
)


def paper_cases():
    """The study cases of ``fmu_build/src/cases.rs``: Table 3 (c1), Table 4 (c2), the R300
    case with a 200 m arc (c3), each flexible/rigid x per_revolution/fixed, and the tangent
    sweep 80..135 km/h (flexible, per_revolution). Rows of ``PAPER_COLUMNS``."""
    rows = []
    curves = [
        (1, 300, 0.142, 60, 800), (1, 400, 0.106, 60, 800), (1, 600, 0.071, 60, 800),
        (1, 800, 0.053, 60, 800), (2, 1000, 0.076, 80, 800), (2, 2000, 0.038, 80, 800),
        (2, 3000, 0.025, 80, 800), (2, 4000, 0.019, 80, 800), (3, 300, 0.142, 60, 200),
    ]
    for group, radius, cant, kmh, arc in curves:
        for flexible in (True, False):
            for strategy in (1, 0):
                tag = "-arc200" if group == 3 else ""
                cid = "c%d-R%d%s-%s-%s" % (group, radius, tag, "flex" if flexible else "rigid",
                                          "rev" if strategy == 1 else "fixed")
                rows.append([cid, radius, cant, arc, repr(kmh / 3.6), str(flexible).lower(), strategy])
    for kmh in range(80, 136, 5):
        rows.append(["t-%03d" % kmh, 0, 0.0, 800, repr(kmh / 3.6), "true", 1])
    return rows


def write_paper(out):
    w = csv.writer(out, lineterminator="\n")
    w.writerow(PAPER_COLUMNS)
    w.writerows(paper_cases())


def read_table(path):
    """Rows of a case table (CSV or TOML) as a list of ``{column: text or value}`` dicts.

    TOML: an array of tables ``[[case]]`` with ``id = "..."`` and the parameters as keys
    (quoted, e.g. ``"vehicle.speed" = 16.7``)."""
    path = pathlib.Path(path)
    if path.suffix.lower() == ".toml":
        if tomllib is None:
            raise SystemExit("TOML case tables need Python >= 3.11")
        data = tomllib.loads(path.read_text())
        rows = []
        for t in data.get("case", []):
            t = dict(t)
            if "id" not in t:
                raise ValueError("%s: a [[case]] without id" % path)
            t["case"] = str(t.pop("id"))
            rows.append(t)
    else:
        with open(path, newline="") as f:
            rows = [r for r in csv.DictReader(f) if any((v or "").strip() for v in r.values())]
        if rows and "case" not in rows[0]:
            raise ValueError("%s: no column 'case'" % path)
    ids = [r["case"] for r in rows]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise ValueError("%s: duplicate case ids %s" % (path, ", ".join(dup)))
    return rows


def convert(var, text):
    """A table cell (text or TOML value) as the Python value of FMI variable ``var``
    (fmpy ``ScalarVariable``). Raises ``ValueError`` for a value of the wrong type."""
    if not isinstance(text, str):
        if var.type == "Boolean":
            return bool(text)
        if var.type in ("Integer", "Enumeration") and float(text) != int(text):
            raise ValueError("%s is an Integer parameter; %r is not an integer" % (var.name, text))
        return int(text) if var.type in ("Integer", "Enumeration") else (float(text) if var.type == "Real" else text)
    t = text.strip()
    if var.type == "Real":
        return float(t)
    if var.type in ("Integer", "Enumeration"):
        return int(t)
    if var.type == "Boolean":
        if t.lower() in ("true", "1"):
            return True
        if t.lower() in ("false", "0"):
            return False
        raise ValueError("%s is a Boolean parameter; %r is not true/false/1/0" % (var.name, text))
    return text


def case_settings(row, variables, length_scale=1.0):
    """``(start_values, stop_time)`` of one case row: the cells converted, the layout sections
    (given or default) scaled by ``length_scale``; ``stop_time`` from the row or the layout
    length over the speed. ``variables``: name -> fmpy ``ScalarVariable``.

    Unknown names are kept as they are (the task then fails in fmpy and is reported; a case
    table with a typo must not stop the other cases)."""
    start = {}
    stop = None
    for name, cell in row.items():
        if name == "case" or cell is None or (isinstance(cell, str) and not cell.strip()):
            continue
        if name == "stop_time":
            stop = float(cell)
            continue
        var = variables.get(name)
        start[name] = convert(var, cell) if var is not None else cell
    if length_scale != 1.0:
        for name in LAYOUT:
            start[name] = float(start.get(name, variables[name].start)) * length_scale
    if stop is None:
        if str(start.get("track.layout.table", "") or "").strip():
            raise ValueError("a case with a layout table needs a stop_time column")
        length = sum(float(start.get(n, variables[n].start)) for n in LAYOUT)
        speed = start.get("vehicle.speed", variables["vehicle.speed"].start)
        try:
            speed = float(speed)
        except (TypeError, ValueError):
            speed = float("nan")
        stop = length / speed if speed > 0 else float("nan")
        if not math.isfinite(stop):
            # left to the FMU to reject (reported as this case's failure)
            stop = 1.0
    return start, stop


if __name__ == "__main__":
    if sys.argv[1:] == ["paper"]:
        write_paper(sys.stdout)
    else:
        raise SystemExit("usage: python -m studies.cases paper > studies/cases/paper.csv")
