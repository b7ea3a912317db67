"""Every bad input is refused cleanly: exit 2, one line naming the value and what is allowed,
no traceback, no file left behind (issue 14).

Each case runs ``truckride.cli.main`` in a fresh folder holding a few fixture files; almost all
fail in argument or output checking, before any simulation (the few that need a model are marked
in their id). The message must contain the given fragment (``match``), so a check that raises
the right type with a wrong or unformatted message fails here.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

import truckride
from truckride.cli import main

GOOD_CSV = "t,a\n" + "".join(f"{i / 100:g},{(-1) ** i * 0.1:g}\n" for i in range(300))
VEHICLE_OF_WRONG_KIND = 'kind = "quarter_car"\nname = "x"\n'

# (id, argv, fragment of the one-line message)
CASES = [
    # ---- road: sizes, numbers, flags, outputs
    ("road-class", ["road", "--road", "Z", "--length", "100", "--dx", "0.05", "--seed", "1"], "unknown road class 'Z'"),
    ("road-class-alias", ["road", "--class", "Z", "--length", "100", "--dx", "0.05", "--seed", "1"], "'Z'"),
    ("road-gd-huge", ["road", "--gd", "1e300", "--length", "100", "--dx", "0.05", "--seed", "1"], "1e300 is not allowed"),
    ("road-gd-neg", ["road", "--gd", "-1", "--length", "100", "--dx", "0.05", "--seed", "1"], "Gd(n0) must be"),
    ("road-gd-nan", ["road", "--gd", "nan", "--length", "100", "--dx", "0.05", "--seed", "1"], "nan is not allowed"),
    ("road-gd-text", ["road", "--gd", "abc", "--length", "100", "--dx", "0.05", "--seed", "1"], "'abc' is not a number"),
    ("road-w", ["road", "--road", "C", "--w", "50", "--length", "100", "--dx", "0.05", "--seed", "1"], "waviness w"),
    ("road-length-huge", ["road", "--road", "C", "--length", "1e12", "--dx", "0.05", "--seed", "1"], "of memory"),
    ("road-dx-tiny", ["road", "--road", "C", "--length", "1e6", "--dx", "1e-9", "--seed", "1"], "of memory"),
    ("road-length-zero", ["road", "--road", "C", "--length", "0", "--dx", "0.05", "--seed", "1"], "0 is not allowed"),
    ("road-length-inf", ["road", "--road", "C", "--length", "inf", "--dx", "0.05", "--seed", "1"], "inf is not allowed"),
    ("road-dx-coarse", ["road", "--road", "C", "--length", "100", "--dx", "0.5", "--seed", "1"], "too coarse"),
    ("road-seed-neg", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "-1"], "seed must be an integer"),
    ("road-seed-big", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "99999999999"], "seed must be"),
    ("road-seed-float", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1.5"], "'1.5' is not an integer"),
    ("road-band-order", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--band", "1", "0.5"],
     "band must be"),
    ("road-band-neg", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--band", "-1", "2"],
     "-1 is not allowed"),
    ("road-track-width", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--track-width", "99"],
     "track width"),
    ("road-method", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--method", "x"], "invalid choice"),
    ("road-both", ["road", "--road", "C", "--gd", "1e-4", "--length", "100", "--dx", "0.05", "--seed", "1"], "not allowed with"),
    ("road-out-suffix", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--out", "r.txt"],
     "must end in .csv"),
    ("road-out-folder", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--crg", "adir.crg"],
     "is a folder"),
    ("road-out-missing", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--out", "no/r.csv"],
     "does not exist"),
    ("road-out-under-file", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--out", "good.csv/x"],
     "is a file"),
    ("road-crg-missing", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--out", "r.csv",
                          "--crg", "ro/r.crg"], "'ro' for 'ro/r.crg' does not exist"),
    ("road-crg-suffix", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--crg", "r.csv"],
     "must end in .crg"),
    ("road-plot-suffix", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--plot", "p.jpg"],
     "must end in .png, .pdf or .svg"),
    ("road-plot-folder", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--plot", "adir"],
     "must end in"),
    ("road-unwritable", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--out", "/proc/r.csv"],
     "cannot write into folder '/proc'"),
    # ---- road-classify: files
    ("classify-missing", ["road-classify", "nofile.csv"], "does not exist"),
    ("classify-folder", ["road-classify", "adir.csv"], "is a folder; a file is expected"),
    ("classify-suffix", ["road-classify", "good.txt"], "must end in .csv or .crg"),
    ("classify-latin1", ["road-classify", "latin1.csv"], "is not UTF-8 text"),
    ("classify-empty", ["road-classify", "empty.csv"], "is empty"),
    ("classify-columns", ["road-classify", "good.csv"], "first column must be 'x'"),
    ("classify-nan", ["road-classify", "nan_road.csv"], "is not finite"),
    ("classify-text-cell", ["road-classify", "text_road.csv"], "is not a number"),
    ("classify-ragged", ["road-classify", "ragged_road.csv"], "fields, header has"),
    ("classify-huge", ["road-classify", "huge.csv"], "MiB can be read"),
    ("classify-band", ["road-classify", "road.csv", "--band", "0", "1"], "0 is not allowed"),
    ("classify-track", ["road-classify", "road.csv", "--track", "middle"], "invalid choice"),
    ("classify-short", ["road-classify", "short_road.csv"], "too short or too coarsely sampled"),
    ("classify-plot", ["road-classify", "road.csv", "--plot", "no/p.png"], "does not exist"),
    # ---- comfort: files, columns, numbers
    ("comfort-missing", ["comfort", "nofile.csv"], "does not exist"),
    ("comfort-folder", ["comfort", "adir"], "is a folder"),
    ("comfort-latin1", ["comfort", "latin1.csv"], "is not UTF-8"),
    ("comfort-huge", ["comfort", "huge.csv"], "MiB can be read"),
    ("comfort-no-time", ["comfort", "notime.csv"], "give the sampling rate with --fs"),
    ("comfort-fs-mismatch", ["comfort", "good.csv", "--fs", "50"], "disagrees with the time column"),
    ("comfort-fs-neg", ["comfort", "good.csv", "--fs", "-5"], "-5 is not allowed"),
    ("comfort-tau-huge", ["comfort", "good.csv", "--tau", "1e9"], "time constant must be"),
    ("comfort-tau-record", ["comfort", "good.csv", "--tau", "10"], "longer than the record"),
    ("comfort-tau-zero", ["comfort", "good.csv", "--tau", "0"], "0 is not allowed"),
    ("comfort-short", ["comfort", "short.csv"], "at least 1 s"),
    ("comfort-nonuniform", ["comfort", "nonuniform.csv"], "uniformly spaced"),
    ("comfort-columns-unknown", ["comfort", "good.csv", "--columns", "zz"], "no column 'zz'"),
    ("comfort-columns-unit", ["comfort", "units.csv", "--columns", "road_z"], "is in m, not an acceleration"),
    ("comfort-columns-empty", ["comfort", "good.csv", "--columns", ","], "at least one column"),
    ("comfort-no-acc", ["comfort", "only_disp.csv"], "has no acceleration column"),
    ("comfort-axis-count", ["comfort", "good.csv", "--axis", "x,y"], "lists 2 axes for 1"),
    ("comfort-axis", ["comfort", "good.csv", "--axis", "q"], "'q'"),
    ("comfort-weighting", ["comfort", "good.csv", "--weighting", "Wq"], "'Wq'"),
    ("comfort-posture", ["comfort", "good.csv", "--posture", "lying"], "'lying'"),
    ("comfort-plot", ["comfort", "good.csv", "--plot", "p.gif"], "must end in"),
    ("comfort-plot-ro", ["comfort", "good.csv", "--plot", "/proc/p.png"], "cannot write into folder"),
    # ---- drive: argument checks (before any model is built)
    ("drive-speed", ["drive", "--speed", "500"], "speed must be > 0 and < 400 km/h"),
    ("drive-speed-neg", ["drive", "--speed", "-10"], "-10 is not allowed"),
    ("drive-duration", ["drive", "--duration", "1e9"], "duration must be > 0 and <= 36000 s"),
    ("drive-duration-zero", ["drive", "--duration", "0"], "0 is not allowed"),
    ("drive-run-in", ["drive", "--duration", "1", "--run-in", "3"], "run-in must be in"),
    ("drive-run-in-neg", ["drive", "--duration", "1", "--run-in", "-1"], "-1 is not allowed"),
    ("drive-segments-huge", ["drive", "--segments", "100000"], "from 1 to 40"),
    ("drive-segments-1000", ["drive", "--segments", "1000"], "from 1 to 40"),
    ("drive-segments-zero", ["drive", "--segments", "0"], "from 1 to 40"),
    ("drive-seed", ["drive", "--seed", "-1"], "seed must be an integer from 0"),
    ("drive-fps", ["drive", "--fps", "7", "--video", "v.mp4"], "must divide 1000 Hz"),
    ("drive-fps-neg", ["drive", "--fps", "-25"], "-25 is not allowed"),
    ("drive-timestep", ["drive", "--timestep", "-1e-3"], "-1e-3 is not allowed"),
    ("drive-out-file", ["drive", "--duration", "1", "--run-in", "0", "--out", "good.csv"], "is a file; a folder is expected"),
    ("drive-out-unwritable", ["drive", "--duration", "1", "--run-in", "0", "--out", "/proc/x/y"], "cannot write into"),
    ("drive-out-under-file", ["drive", "--duration", "1", "--run-in", "0", "--out", "good.csv/sub"], "is a file"),
    ("drive-video-suffix", ["drive", "--video", "v.avi"], "must end in .mp4"),
    ("drive-video-folder", ["drive", "--video", "adir.mp4"], "is a folder"),
    ("drive-video-missing", ["drive", "--video", "no/v.mp4"], "does not exist"),
    ("drive-plot-suffix", ["drive", "--plot", "p.bmp"], "must end in"),
    ("drive-plot-folder", ["drive", "--plot", "adir.png"], "is a folder"),
    ("drive-envelope-needs", ["drive", "--envelope", "0.2,2"], "--envelope needs --controller"),
    ("drive-damper-needs", ["drive", "--damper", "onoff"], "--damper needs --controller"),
    ("drive-param-needs", ["drive", "--controller-param", "c_sky=1"], "--controller-param needs --controller"),
    ("drive-stream-video", ["drive", "--stream", "--video", "v.mp4"], "--video needs a drive of at most"),
    ("drive-params-missing", ["drive", "--params", "nofile.toml"], "does not exist"),
    ("drive-params-unknown", ["drive", "--params", "heavy"], "unknown parameter set 'heavy'"),
    ("drive-params-kind", ["drive", "--params", "qc.toml"], "is of kind 'quarter_car'"),
    ("drive-params-latin1", ["drive", "--params", "latin1.toml"], "not UTF-8"),
    ("drive-params-folder", ["drive", "--params", "adir.toml"], "is a folder"),
    ("drive-params-syntax", ["drive", "--params", "bad.toml"], "is not valid TOML"),
    ("drive-params-key", ["drive", "--params", "unknown_key.toml"], "unknown key"),
    ("drive-cam-larger-than-tire", ["drive", "--params", "big_cam.toml", "--duration", "1", "--run-in", "0"],
     "tandem cam half height b_e = 0.9 m is larger than the tire"),
    ("drive-tires-mixed", ["drive", "--params", "mixed_tires.toml"], "must follow the same road"),
    ("drive-tire-kind", ["drive", "--params", "spline_tire.toml"], "tire envelope"),
    ("drive-tire-choice", ["drive", "--tire", "spline"], "invalid choice: 'spline'"),
    # ---- drive: checks that need the parameter set (fast, no simulation)
    ("drive-controller", ["drive", "--controller", "zz", "--duration", "1", "--run-in", "0"], "unknown controller 'zz'"),
    ("drive-controller-param", ["drive", "--controller", "skyhook", "--controller-param", "zzz=1", "--duration", "1",
                                "--run-in", "0"], "allowed: c_sky"),
    ("drive-controller-param-form", ["drive", "--controller", "skyhook", "--controller-param", "zzz", "--duration", "1",
                                     "--run-in", "0"], "must be KEY=VALUE"),
    ("drive-envelope-neg", ["drive", "--controller", "skyhook", "--envelope", "-1,2", "--duration", "1", "--run-in", "0"],
     "envelope"),
    ("drive-envelope-form", ["drive", "--controller", "skyhook", "--envelope", "1", "--duration", "1", "--run-in", "0"],
     "--envelope must be LO,HI"),
    ("drive-damper", ["drive", "--controller", "skyhook", "--damper", "zz", "--duration", "1", "--run-in", "0"],
     "unknown damper 'zz'"),
    ("drive-road", ["drive", "--road", "Q", "--duration", "1", "--run-in", "0"], "'Q'"),
    # ---- demo
    ("demo-length", ["demo", "--out", "d", "--length", "10"], "lengthen the road"),
    ("demo-length-huge", ["demo", "--out", "d", "--length", "1e12"], "road length must be"),
    ("demo-road", ["demo", "--out", "d", "--road", "Q"], "'Q'"),
    ("demo-seed", ["demo", "--out", "d", "--seed", "-3"], "seed must be"),
    ("demo-speed", ["demo", "--out", "d", "--speed", "0"], "0 is not allowed"),
    ("demo-out-file", ["demo", "--out", "good.csv"], "is a file"),
    ("demo-params-kind", ["demo", "--out", "d", "--params", "qc.toml"], "is of kind"),
    # ---- modes, modal-drive, sine-study
    ("modes-n-huge", ["modes", "--n", "100000"], "from 0 to 20"),
    ("modes-n-neg", ["modes", "--n", "-1"], "from 0 to 20"),
    ("modes-n-text", ["modes", "--n", "three"], "'three' is not an integer"),
    ("modes-params-kind", ["modes", "--params", "qc.toml"], "is of kind 'quarter_car'"),
    ("modes-params-missing", ["modes", "--params", "no.toml"], "does not exist"),
    ("modal-length", ["modal-drive", "--length", "1e9"], "road length must be"),
    ("modal-fs-low", ["modal-drive", "--fs", "100"], "sampling rate must be >= 250"),
    ("modal-size", ["modal-drive", "--length", "100000", "--fs", "20000"], "of memory"),
    ("modal-short", ["modal-drive", "--length", "50"], "lengthen the road"),
    ("modal-seed", ["modal-drive", "--seed", "-1"], "seed must be"),
    ("modal-plot", ["modal-drive", "--plot", "no/p.png"], "does not exist"),
    ("sine-duration", ["sine-study", "--duration", "1"], "duration must be >= 6"),
    ("sine-omega", ["sine-study", "--omega", "0"], "0 is not allowed"),
    ("sine-plot", ["sine-study", "--plot", "p.txt"], "must end in"),
    # ---- damper-loop
    ("damper-model", ["damper-loop", "--model", "zz"], "unknown damper model 'zz'"),
    ("damper-freq", ["damper-loop", "--freq", "-1"], "excitation frequency must be"),
    ("damper-amp", ["damper-loop", "--amp", "5"], "displacement amplitude must be"),
    ("damper-cycles", ["damper-loop", "--cycles", "100000"], "from 1 to 1000"),
    ("damper-steps", ["damper-loop", "--steps", "1"], "from 20 to 100000"),
    ("damper-command", ["damper-loop", "--command", "-1"], "damper command must be"),
    ("damper-plot", ["damper-loop", "--plot", "adir.png"], "is a folder"),
    # ---- quarter-car
    ("qc-duration", ["quarter-car", "--duration", "1e9"], "duration must be >= 0.5"),
    ("qc-seed", ["quarter-car", "--seed", "-1"], "seed must be"),
    ("qc-controller", ["quarter-car", "--controller", "zz"], "unknown controller 'zz'"),
    ("qc-input", ["quarter-car", "--input", "sine"], "invalid choice"),
    ("qc-plot", ["quarter-car", "--plot", "no/q.png"], "does not exist"),
    # ---- rig, rig-rsm
    ("rig-duration", ["rig", "--duration", "0.001"], "duration must be >= 1.5"),
    ("rig-current-high", ["rig", "--current", "3"], "damper current must be in [0, 1] A"),
    ("rig-fs", ["rig", "--fs", "1e9"], "step rate must be"),
    ("rig-freq", ["rig", "--freq", "0"], "cam frequency must be"),
    ("rig-current", ["rig", "--current", "-0.1"], "damper current must be a finite number >= 0 A"),
    ("rig-dead-weight", ["rig", "--dead-weight", "-5"], "dead weight must be"),
    ("rig-params", ["rig", "--params", "none"], "'none'"),
    ("rig-params-latin1", ["rig", "--params", "latin1.toml"], "not UTF-8"),
    ("rig-plot", ["rig", "--plot", "/proc/rig.png"], "cannot write into"),
    ("rsm-power", ["rig-rsm", "--source", "thesis-table", "--power", "1e6"], "response power must be"),
    ("rsm-seed", ["rig-rsm", "--source", "thesis-table", "--seed", "-1"], "seed must be an integer from 0"),
    ("rsm-alpha", ["rig-rsm", "--source", "thesis-table", "--alpha-in", "2"], "alpha-in must be"),
    ("rsm-source", ["rig-rsm", "--source", "table"], "unknown rsm source 'table'"),
    # ---- validate
    ("validate-out-file", ["validate", "--quick", "--out", "good.csv"], "is a file; a folder is expected"),
    ("validate-group", ["validate", "--group", "zz"], "invalid choice"),
    # ---- the program itself
    ("unknown-command", ["fly"], "invalid choice"),
    ("unknown-flag", ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--colour", "red"],
     "unrecognized arguments"),
]


def _fixtures(d) -> None:
    (d / "adir").mkdir()
    (d / "adir.csv").mkdir()
    (d / "adir.mp4").mkdir()
    (d / "adir.crg").mkdir()
    (d / "adir.png").mkdir()
    (d / "adir.toml").mkdir()
    (d / "good.csv").write_text(GOOD_CSV)
    (d / "good.txt").write_text(GOOD_CSV)
    (d / "notime.csv").write_text("a,b\n" + "1,2\n" * 10)
    (d / "short.csv").write_text("t,a\n0,1\n0.01,2\n0.02,3\n")
    (d / "nonuniform.csv").write_text("t,a\n0,1\n0.01,2\n0.05,3\n0.06,1\n")
    (d / "units.csv").write_text("# units: t=s,a=m/s^2,road_z=m\nt,a,road_z\n"
                                 + "".join(f"{i / 100:g},0.1,0.01\n" for i in range(300)))
    (d / "only_disp.csv").write_text("# units: t=s,road_z=m\nt,road_z\n" + "".join(f"{i / 100:g},0.01\n" for i in range(300)))
    (d / "latin1.csv").write_bytes("x,z\n0,1\n# caf\xe9\n".encode("latin-1"))
    (d / "empty.csv").write_text("")
    (d / "nan_road.csv").write_text("x,z\n" + "".join(f"{i * 0.05:g},{'nan' if i == 5 else 0}\n" for i in range(50)))
    (d / "text_road.csv").write_text("x,z\n0,0\n0.05,abc\n0.1,0\n")
    (d / "ragged_road.csv").write_text("x,z\n0,0\n0.05,0,1\n0.1,0\n")
    (d / "short_road.csv").write_text("x,z\n" + "".join(f"{i * 0.05:g},0.001\n" for i in range(10)))
    (d / "road.csv").write_text("x,z\n" + "".join(f"{i * 0.05:g},{0.001 * (-1) ** i}\n" for i in range(4000)))
    with open(d / "huge.csv", "wb") as fh:  # sparse: 300 MiB on paper, no disk
        fh.truncate(300 * 2**20)
    (d / "qc.toml").write_text(VEHICLE_OF_WRONG_KIND)
    (d / "latin1.toml").write_bytes('name = "caf\xe9"\n'.encode("latin-1"))
    (d / "bad.toml").write_text("name = = 1\n")
    (d / "unknown_key.toml").write_text('name = "x"\nwheels = 6\n')
    real = (Path(truckride.__file__).parent / "params" / "realistic.toml").read_text(encoding="utf-8")
    cam = 'envelope = "cam"\n'
    (d / "big_cam.toml").write_text(real.replace(cam, cam + "cam_half_height = 0.9\n", 1))
    (d / "mixed_tires.toml").write_text(real.replace('envelope = "cam"         # as front', 'envelope = "point"  # not as front', 1))
    (d / "spline_tire.toml").write_text(real.replace(cam, 'envelope = "spline"\n', 1))


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _fixtures(tmp_path)
    return tmp_path


def _tree(d) -> set:
    return {str(p.relative_to(d)) for p in d.rglob("*")}


@pytest.mark.parametrize("argv, fragment", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_input_is_refused_cleanly(workdir, capsys, argv, fragment):
    before = _tree(workdir)
    try:
        rc = main(argv)
    except SystemExit as exc:  # argparse: usage errors
        rc = exc.code
    cap = capsys.readouterr()
    err = cap.err.strip().splitlines()
    assert rc == 2, cap.err
    assert "Traceback" not in cap.err
    assert len([ln for ln in err if not ln.startswith("usage:")]) == 1, cap.err
    assert fragment in cap.err, cap.err
    assert _tree(workdir) == before, "a refused run left files behind"


def test_there_are_at_least_100_cases():
    assert len(CASES) >= 100
    assert len({c[0] for c in CASES}) == len(CASES)


#: root without the capabilities that let it write anywhere (CAP_DAC_OVERRIDE and friends), dropped
#: from the bounding set so that the child cannot regain them: a read-only folder is read-only to it.
#: (Dropping to ``nobody`` instead fails where the interpreter lives under a private /root.)
_UNPRIVILEGED = ["setpriv", "--bounding-set=-dac_override,-dac_read_search,-fowner",
                 "--inh-caps=-dac_override,-dac_read_search,-fowner"]


def _unprivileged_prefix(folder: Path) -> list[str] | None:
    """The command prefix that makes this root process unprivileged for ``folder`` (mode 555), or
    None where there is no way (no setpriv, or the container forbids dropping capabilities)."""
    import shutil
    import subprocess

    if shutil.which("setpriv") is None:
        return None
    probe = subprocess.run([*_UNPRIVILEGED, sys.executable, "-c",
                            f"open({str(folder / 'probe')!r}, 'w')"], capture_output=True, text=True, timeout=60)
    if probe.returncode == 0:  # the drop did not take: still writes into the folder
        (folder / "probe").unlink()
        return None
    return _UNPRIVILEGED if "PermissionError" in probe.stderr else None


@pytest.mark.skipif(sys.platform == "win32", reason="POSIX permissions")
def test_read_only_folder_is_refused_before_work(workdir, capsys):
    """A folder the user cannot write into is refused before any work, in one line. Root writes
    everywhere, so as root (CI containers) the run is a subprocess with those capabilities dropped."""
    import subprocess

    ro = workdir / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    argv = ["road", "--road", "C", "--length", "100", "--dx", "0.05", "--seed", "1", "--out", "r.csv",
            "--crg", "ro/r.crg"]
    try:
        if os.geteuid() != 0:
            assert main(argv) == 2
            err = capsys.readouterr().err
        else:
            prefix = _unprivileged_prefix(ro)
            if prefix is None:
                pytest.skip("running as root with no way to drop the write-anywhere capabilities (setpriv)")
            run = subprocess.run([*prefix, sys.executable, "-c",
                                  "import sys; from truckride.cli import main; sys.exit(main(sys.argv[1:]))", *argv],
                                 capture_output=True, text=True, timeout=300, cwd=workdir)
            assert run.returncode == 2, run.stderr
            err = run.stderr
        assert "cannot write into folder 'ro'" in err
        assert len(err.strip().splitlines()) == 1, err
        assert not (workdir / "r.csv").exists()
        assert not list(ro.iterdir())
    finally:
        ro.chmod(0o755)


def test_negative_pair_is_a_value_not_an_option():
    """``--envelope -1,2`` reaches the envelope check instead of argparse's 'expected one argument'."""
    from truckride.cli import build_parser

    with pytest.raises(SystemExit):  # -.5e-1 is read as a value, and refused by the run-in type
        build_parser().parse_args(["drive", "--run-in", "-.5e-1"])
    args = build_parser().parse_args(["drive", "--envelope", "-1,2"])
    assert args.envelope == "-1,2"
