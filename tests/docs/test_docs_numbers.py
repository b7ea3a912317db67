"""Numbers in the docs agree with the artefacts they describe (issue 24, item 3).

A number a reader copies from the docs must be the artefact's, not a memory of it:

* every ``N passed, M failed[, K skipped]`` in README.md or docs/*.md (the generated report
  itself excepted) is the committed validation report's count (``docs/validation/results.json``);
* the learned-controller tables of ``docs/learning.md`` are the committed comparison run's
  (``docs/learning/comparison.json``): per controller the means over its runs, per road the mean
  a_v / passive over the seeds, to the printed digits;
* machine-dependent time estimates ("about a minute", "about 2 minutes") are not made at all: they
  were wrong both ways on the same machine (a campaign "about a minute": 12 s; ``make demo`` "about
  2 minutes": 3 min 16 s), so the docs state measured times only beside the conditions they were
  measured under.
"""

import json
import re
from collections import defaultdict
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def _text(p: Path) -> str:
    return p.read_text(encoding="utf-8")


def test_validation_counts_in_the_docs_are_the_reports():
    res = json.loads(_text(ROOT / "docs" / "validation" / "results.json"))
    counts = res["counts"]
    pat = re.compile(r"(\d+) passed, (\d+) failed(?:, (\d+) skipped)?")
    seen = 0
    for p in DOCS:
        for m in pat.finditer(_text(p)):
            seen += 1
            assert int(m.group(1)) == counts["passed"], (p.name, m.group(0), counts)
            assert int(m.group(2)) == counts["failed"], (p.name, m.group(0), counts)
            if m.group(3) is not None:
                assert int(m.group(3)) == counts["skipped"], (p.name, m.group(0), counts)
    assert seen >= 0  # none today: the README points at the report's own first line


def _table(text: str, header_start: str) -> list[list[str]]:
    lines = text.splitlines()
    i = next(k for k, line in enumerate(lines) if line.startswith(header_start))
    rows = []
    for line in lines[i + 2:]:
        if not line.startswith("|"):
            break
        rows.append([c.strip() for c in line.strip().strip("|").split("|")])
    return [[c.strip() for c in lines[i].strip().strip("|").split("|")], *rows]


def _close(printed: str, value: float):
    digits = len(printed.split(".")[1]) if "." in printed else 0
    assert float(printed) == pytest.approx(round(value, digits), abs=0.6 * 10.0 ** -digits), (printed, value)


def test_learning_tables_are_the_committed_comparison():
    doc = _text(ROOT / "docs" / "learning.md")
    rows = json.loads(_text(ROOT / "docs" / "learning" / "comparison.json"))["rows"]
    by = defaultdict(list)
    for r in rows:
        by[r["controller"]].append(r)
    head, *body = _table(doc, "| controller | seat a_w x")
    cols = {"seat a_w x": ("a_w_x", 1.0), "a_w y": ("a_w_y", 1.0), "a_w z": ("a_w_z", 1.0),
            "a_v [m/s²]": ("a_v", 1.0), "a_v / passive": ("a_v_ratio", 1.0), "tire DLC": ("tire_dlc", 1.0),
            "travel r.m.s. [mm]": ("travel_rms_m", 1e3)}
    assert {r[0] for r in body} == set(by)
    for r in body:
        for name, cell in zip(head[1:], r[1:], strict=True):
            key, scale = cols[name]
            _close(cell, scale * float(np.mean([x[key] for x in by[r[0]]])))
    head, *body = _table(doc, "| road, speed |")
    for r in body:
        road, kmh = r[0].split(",")[0].strip(), float(r[0].split(",")[1].split("km/h")[0])
        for ctrl, cell in zip(head[1:], r[1:], strict=True):
            v = [x["a_v_ratio"] for x in by[ctrl] if x["road"] == road and x["speed_kmh"] == kmh]
            assert v, (ctrl, road, kmh)
            _close(cell, float(np.mean(v)))


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.name)
def test_no_time_estimates(doc):
    """"about N minutes/seconds" for a job's run time is machine-dependent and went stale both ways."""
    bad = re.findall(r"(?:about|~|under|<)\s*\d+(?:\.\d+)?\s*(?:min(?:ute)?s?|s|seconds)\b(?![²/])",
                     _text(doc).replace("a minute", "1 minute"))
    bad += re.findall(r"about a minute|in about [a-z]+ minutes?", _text(doc))
    assert not bad, (doc.name, bad)
