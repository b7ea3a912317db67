"""The offscreen video (issue 24 item 1): the road as MuJoCo sees it coloured by height, the
overlay's running a_w, frames streamed to the encoder (one at a time), the legend."""

import numpy as np
import pytest


def test_road_colour_map_shows_roughness_and_saturates_on_an_obstacle():
    from truckride.truck.video import road_colour_map

    rng = np.random.default_rng(1)
    x = np.arange(0, 100, 0.05)
    z = np.tile(0.003 * rng.standard_normal(x.size) + 0.05 * np.sin(x / 30.0), (3, 1))  # roughness + long wave
    z[:, 1000:1060] += 0.075  # a 75 mm hump
    rgb, span = road_colour_map(z, 0.05)
    assert rgb.shape == (3, x.size, 3) and rgb.dtype == np.uint8
    assert 0.006 < span < 0.012  # 3 robust sigma of the 3 mm roughness (the long wave and the hump left out)
    hump = rgb[0, 1010:1050].astype(int)
    assert (hump[:, 0] > 150).all() and (hump[:, 2] < 100).all()  # red, saturated
    assert np.ptp(rgb[0, :900, 0]) > 100  # the roughness varies the colour


def test_running_aw_ends_at_the_reports_a_w():
    from truckride.comfort import evaluate
    from truckride.truck.video import running_aw

    fs = 1000.0
    t = np.arange(0, 12, 1 / fs)
    a = np.sin(2 * np.pi * 4 * t) + 0.3 * np.sin(2 * np.pi * 11 * t)
    aw = running_aw(a, fs, run_in=2.0)
    assert np.isnan(aw[: int(2 * fs)]).all() and np.isfinite(aw[int(2 * fs):]).all()
    ref = evaluate(a[int(2 * fs):], fs, axis="z", location="seat").a_w
    assert aw[-1] == pytest.approx(ref, rel=0.02)  # the report's a_w over the same span (FFT vs IIR weighting)


_RENDER = """
import json, sys
import mediapy
from truckride.render import select_gl_backend
select_gl_backend()  # before mujoco is first imported: hence a process of its own
from truckride.truck import video
from truckride.truck.drive import run_drive

sim, _, sig, _ = run_drive("realistic", road="C", speed_kmh=60, duration=0.3, seed=1, run_kwargs={"trace_rate": 20.0})
before = sim.model.tex_data.copy()
m, span = video._visual_spec_model(sim)
tid = m.mat_texid[m.geom_matid[m.geom("road").id]][1]
seen = []
real = mediapy.VideoWriter

class Spy(real):  # every frame reaches the encoder as it is rendered
    def add_image(self, image):
        seen.append(list(image.shape))
        super().add_image(image)

mediapy.VideoWriter = Spy
n = video.render_video(sim, sys.argv[1], fps=20.0, width=320, height=240, signals=sig, run_in=0.1)
print(json.dumps({"n": n, "seen": seen, "trace": len(sim.qpos_trace), "tex_w": int(m.tex_width[tid]),
                  "ncol": int(sim.heightfield.ncol), "span": span,
                  "untouched": bool((sim.model.tex_data == before).all())}))
"""


def test_video_streams_frames_with_overlay_and_height_texture(tmp_path):
    import json
    import subprocess
    import sys

    out = tmp_path / "v.mp4"
    p = subprocess.run([sys.executable, "-c", _RENDER, str(out)], capture_output=True, text=True, timeout=600,
                       cwd=tmp_path)
    assert p.returncode == 0, p.stderr[-2000:]
    r = json.loads(p.stdout.strip().splitlines()[-1])
    assert r["n"] == len(r["seen"]) == r["trace"] > 3 and r["seen"][0] == [240, 320, 3]
    assert r["tex_w"] == min(r["ncol"], 8192) and r["span"] > 0 and r["untouched"]
    assert out.stat().st_size > 1000 and not list(tmp_path.glob(".*tmp*"))
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()
