"""Row kinds: a row that cannot fail, or that compares a model with itself, is not a validation pass.

Issue 24 item 11. Framework part with tiny checks built here (no physics); then the rows the issue
names, from the registered checks: the thesis chapter-3 claims met only because our exposure is
0 h and the "exposure table computed" row (not discriminating), the driver's MuJoCo-vs-Patil rows
(consistency, the same links assembled twice).
"""

import json

import pytest

from truckride.errors import InputError
from truckride.validate import KINDS, Check, run_checks, write_report
from truckride.validate.core import CheckResult, check, registered
from truckride.validate.runner import load_checks


def _rows(ctx):
    return [ctx.result("outside reference", 1.0, "== 1", "closed form", True),
            ctx.result("cannot fail", 0.0, "<= 1", "a bound met at the end of the scale", True,
                       kind="not discriminating")]


def _same(ctx):
    return ctx.result("model vs itself", 0.0, "<= 1e-9", "the same matrices", True)


def _broken(ctx):
    return ctx.result("model vs itself, broken", 1.0, "<= 1e-9", "the same matrices", False)


def _checks():
    return [Check("rows", "standards", _rows, True, ""),
            Check("same", "standards", _same, True, "", "consistency"),
            Check("broken", "standards", _broken, True, "", "consistency")]


def test_unknown_kind_is_one_line_input_error():
    with pytest.raises(InputError, match=r"check kind 'proof' is unknown; allowed: 'validation', 'consistency'"):
        check("standards", "never registered", kind="proof")
    with pytest.raises(InputError, match="check kind 'proof' is unknown"):
        CheckResult("x", "standards", 1.0, "", "", True, kind="proof")


def test_only_validation_passes_count_and_every_kind_can_fail(tmp_path):
    run = run_checks(checks=_checks(), out_dir=tmp_path)
    kinds = {r.name: r.kind for r in run.results}
    # the check's kind fills rows that do not set their own; a row's own kind wins
    assert kinds == {"outside reference": "validation", "cannot fail": "not discriminating",
                     "model vs itself": "consistency", "model vs itself, broken": "consistency"}
    assert run.count("passed") == 3 and run.count("passed", "validation") == 1
    # a failing consistency row still fails the run
    assert not run.ok and run.count("failed") == 1
    assert run.summary().startswith(
        "validate (full): FAILED — 1 validation passes (+ 1 consistency passes, 1 not discriminating: not counted "
        "as validation), 1 failed, 0 skipped")
    data = write_report(run, tmp_path)
    assert data["counts_by_kind"] == {
        "validation": {"passed": 1, "failed": 0, "skipped": 0},
        "consistency": {"passed": 1, "failed": 1, "skipped": 0},
        "not discriminating": {"passed": 1, "failed": 0, "skipped": 0}}
    assert [r["kind"] for r in json.loads((tmp_path / "results.json").read_text())["results"]] == [
        "validation", "not discriminating", "consistency", "consistency"]
    md = (tmp_path / "index.md").read_text(encoding="utf-8")
    assert "| standards | 1 | 1 | 1 | 1 | 0 |" in md  # validation, consistency, not discriminating, failed, skipped
    assert "| cannot fail | not discriminating | 0 | <= 1 | a bound met at the end of the scale | ➖ not counted |" in md
    assert "| model vs itself | consistency | 0 | <= 1e-9 | the same matrices | ✅ pass |" in md
    line = next(r.line() for r in run.results if r.name == "model vs itself")
    assert line.startswith("[PASS, consistency] standards: model vs itself")


def test_registered_kinds_of_the_named_checks():
    load_checks()
    kind = {c.name: c.kind for c in registered()}
    assert set(kind.values()) <= set(KINDS)
    for name in ("MuJoCo driver natural frequencies vs the 7-DOF model",
                 "MuJoCo driver transmissibility and apparent mass (linearised) vs the 7-DOF model",
                 "MuJoCo driver on a shaker (time stepping) vs the 7-DOF model",
                 "matched physics: MuJoCo truck vs pitch-plane modal model, single-track road",
                 "MuJoCo quarter car vs analytic: passive and every controller, bump and random"):
        assert kind[name] == "consistency", name
    # the driver's comparisons with people, and the closed forms, stay validation
    for name in ("driver apparent mass vs ISO 5982-style range (approximation file)",
                 "bare frame at the default N vs Euler–Bernoulli beam and St-Venant shaft",
                 "analytic quarter car vs the Hedrick–Butsuen invariant point",
                 "ISO 8041-1 Table 8 saw-tooth bursts through the whole chain"):
        assert kind[name] == "validation", name


def test_thesis_exposure_rows_met_at_0_h_are_not_discriminating():
    """The real chapter-3 check: its '<= h' claims met with 0 h and its did-it-run row are labelled
    and left out of the validation passes; its informative rows stay validation."""
    load_checks()
    ch3 = [c for c in registered() if c.name.startswith("ch. 3: exposure time")]
    run = run_checks(checks=ch3)
    rows = {r.name: r for r in run.results}
    not_disc = {n for n, r in rows.items() if r.kind == "not discriminating"}
    assert not_disc == {"H3 (C) at 100 km/h, all: shortest allowed exposure",
                        "H4 (D) at 40 km/h, all: shortest allowed exposure",
                        "H4 (D) at 80 km/h, all: shortest allowed exposure",
                        "exposure table computed for H1–H4 × 40/60/80/100 km/h (seat and 7 segments)"}
    for n in not_disc - {"exposure table computed for H1–H4 × 40/60/80/100 km/h (seat and 7 segments)"}:
        assert rows[n].measured == 0.0 and rows[n].passed and "Not discriminating: our allowed exposure is 0 h" in rows[n].notes
    # the rows that could go either way keep their kind (today they fail: a real disagreement)
    assert rows["H2 (B) at 100 km/h, seat: shortest allowed exposure"].kind == "validation"
    assert rows["H3 (C) at 40 km/h, all: shortest allowed exposure"].kind == "validation"  # 0 h against >= 1.5 h
    assert run.count("passed", "validation") == 0
    assert "0 validation passes (+ 4 not discriminating: not counted as validation)" in run.summary()
