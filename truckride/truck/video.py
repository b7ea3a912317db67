"""Offscreen video of a run: a camera following the truck, the road as MuJoCo sees it, an overlay.

Rendering uses OSMesa or EGL on the CPU (:func:`truckride.render.select_gl_backend`, which must run
before mujoco is first imported: the CLI calls it first) and the ffmpeg of imageio-ffmpeg through
mediapy's :class:`~mediapy.VideoWriter`: each frame goes to the encoder as it is rendered, so the
memory stays flat whatever the length of the drive.  The states come from
``TruckSimulation.run(trace_rate=fps)``; exaggeration scales the frame's bend and twist hinge
angles (picture only, not the physics).

What the picture shows (all visual, on a model built for the renderer; the physics and the road
the tires roll on are untouched):

* **the road** is MuJoCo's heightfield itself — the surface the tires read (every obstacle
  included: a hump is drawn where and as high as the wheels meet it) — **at true scale, with no
  vertical exaggeration** of road or wheels.  Its colour is a height map of the same data: the
  height about its running mean over :data:`DETREND_M` (the roughness the suspension feels; the
  long waves it rides over are left out of the colour), blue low, red high, the colour range
  ±3 robust standard deviations of that roughness (1.4826 × its median absolute deviation: an
  obstacle beyond it saturates), written in the
  legend.  The few millimetres of a class C road cannot be seen at this distance as relief;
  the colour makes them visible without drawing anything the tires do not see;
* **the overlay** (``overlay=True``, top left): time [s], speed [km/h] and the seat's running
  vertical a_w [m/s²] — the r.m.s. of the Wk-weighted seat acceleration from the end of the
  run-in to the frame's time (ISO 2631-1 eq. 1 over the span so far; "run-in" before it);
* **the legend** (bottom left): what the colour means and its range, the scale (true), the
  exaggeration of the frame's bending where it is not 1.
"""

from __future__ import annotations

import numpy as np

from truckride._validate import in_range, positive

__all__ = ["render_video", "DETREND_M", "road_colour_map", "running_aw"]

#: [m] span of the running mean the road colour is taken about (longer waves are not coloured)
DETREND_M = 5.0
#: the widest road texture [texels] (along the road; OpenGL's guaranteed texture size)
_MAX_TEX = 8192


def road_colour_map(z: np.ndarray, dx: float) -> tuple[np.ndarray, float]:
    """Colours (nrow, ncol, 3) uint8 of a heightfield's heights ``z`` (nrow, ncol) [m] and the
    half range [m] they span: the height about its running mean over :data:`DETREND_M` along the
    road (columns ``dx`` [m] apart), on a diverging map (blue −, white 0, red +) clipped at ±3 robust σ (module notes)."""
    from matplotlib import colormaps
    from scipy.ndimage import uniform_filter1d

    z = np.asarray(z, dtype=float)
    w = max(1, int(round(DETREND_M / max(dx, 1e-9))))
    rough = z - uniform_filter1d(z, size=min(w, z.shape[1]), axis=1, mode="nearest")
    # a robust sigma (1.4826 x the median absolute deviation): an obstacle saturates the colour
    # instead of washing out the roughness of the road around it
    span = float(3.0 * 1.4826 * np.median(np.abs(rough - np.median(rough)))) or 1e-3
    rgb = colormaps["coolwarm"](np.clip(0.5 + 0.5 * rough / span, 0.0, 1.0))[..., :3]
    return (255 * rgb).astype(np.uint8), span


def running_aw(a_z: np.ndarray, fs: float, run_in: float) -> np.ndarray:
    """Running vertical a_w [m/s²] at every sample: r.m.s. of the Wk-weighted ``a_z`` from ``run_in``
    [s] to the sample (NaN before ``run_in``)."""
    from truckride.comfort.digital import weight

    aw = weight(np.asarray(a_z, dtype=float), fs, "Wk")
    i0 = int(round(run_in * fs))
    out = np.full(aw.size, np.nan)
    if i0 < aw.size:
        c = np.cumsum(aw[i0:] ** 2)
        out[i0:] = np.sqrt(c / np.arange(1, c.size + 1))
    return out


def _visual_spec_model(sim):
    """The truck with its drawing geoms (as ``sim.visual_model()``) and the road coloured by height:
    (model, colour half range [m])."""
    import dataclasses

    import mujoco

    from truckride.truck.builder import build_truck_spec

    ts = build_truck_spec(sim.params, dataclasses.replace(sim.options, visual=True), x_start=sim.x_start,
                          road=sim.heightfield, driver=sim.driver, speed=sim.speed)
    spec = ts.spec
    hf = sim.heightfield
    z = hf.size[2] * np.asarray(hf.data, dtype=float)  # row 0 at -y, column 0 at the road's start
    dx = 2.0 * hf.size[0] / max(hf.ncol - 1, 1)
    rgb, span = road_colour_map(z, dx)
    if rgb.shape[1] > _MAX_TEX:  # nearest column: a long drive's road still fits one texture
        rgb = rgb[:, np.linspace(0, rgb.shape[1] - 1, _MAX_TEX).round().astype(int)]
    rgb = np.repeat(rgb, 4, axis=0)  # a few texels per row: the two tracks keep their own colours
    # MuJoCo's image rows run from the top (v = 1, +y) down: flip so that row 0 (-y) is at v = 0
    rgb = np.ascontiguousarray(rgb[::-1])
    tex = spec.add_texture(name="road_height", type=mujoco.mjtTexture.mjTEXTURE_2D, width=rgb.shape[1],
                           height=rgb.shape[0], nchannel=3)
    tex.data = rgb.tobytes()
    mat = spec.add_material(name="road_height_map")
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "road_height"
    mat.texuniform = False
    mat.texrepeat = [1.0, 1.0]  # the texture once over the whole field
    mat.specular, mat.shininess = 0.1, 0.2
    spec.geom("road").material = "road_height_map"
    return spec.compile(), span


def _font(size: int):
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1: the bitmap font
        return ImageFont.load_default()


def _panel(draw, xy, lines, font, pad=6):
    """A translucent box with ``lines`` of text at ``xy`` (top left); returns its bottom y."""
    x, y = xy
    h = font.size + 4 if hasattr(font, "size") else 14
    w = max(int(draw.textlength(t, font=font)) for t in lines) + 2 * pad
    draw.rectangle([x, y, x + w, y + h * len(lines) + 2 * pad], fill=(0, 0, 0, 150))
    for i, t in enumerate(lines):
        draw.text((x + pad, y + pad + i * h), t, fill=(255, 255, 255, 255), font=font)
    return y + h * len(lines) + 2 * pad


def _decorate(frame, overlay_lines, legend_lines, span_mm, font):
    """Overlay (top left) and legend with the road's colour bar (bottom left) drawn into ``frame``."""
    from matplotlib import colormaps
    from PIL import Image, ImageDraw

    img = Image.fromarray(frame).convert("RGBA")
    layer = Image.new("RGBA", img.size, (0, 0, 0, 0))
    draw = ImageDraw.Draw(layer)
    if overlay_lines:
        _panel(draw, (10, 10), overlay_lines, font)
    if legend_lines:
        h = (font.size + 4 if hasattr(font, "size") else 14) * len(legend_lines) + 12
        top = img.size[1] - h - 40
        _panel(draw, (10, top), legend_lines, font)
        bar_w, x0, y0 = 240, 16, img.size[1] - 32
        cmap = colormaps["coolwarm"]
        for i in range(bar_w):
            c = tuple(int(255 * v) for v in cmap(i / (bar_w - 1))[:3]) + (255,)
            draw.line([x0 + i, y0, x0 + i, y0 + 12], fill=c)
        draw.text((x0 + bar_w + 8, y0 - 2), f"-{span_mm:.3g} ... +{span_mm:.3g} mm", fill=(255, 255, 255, 255),
                  font=font)
    return np.asarray(Image.alpha_composite(img, layer).convert("RGB"))


def render_video(sim, path, *, fps: float = 30.0, width: int = 960, height: int = 540, exaggerate: float = 1.0,
                 progress: bool = False, signals=None, run_in: float = 0.0, overlay: bool = True) -> int:
    """Render ``sim.qpos_trace`` (recorded at ``fps``) to ``path`` (.mp4); returns the frame count.

    Parameters
    ----------
    progress : bool
        A tqdm bar over the frames on stderr (the CLI asks for it on a terminal only); each frame is
        encoded as it is rendered, so the bar covers the whole work.
    signals : Signals, optional
        The run's signals: the overlay's running seat a_w needs ``seat_acc_z`` (without them the
        overlay shows time and speed only).
    run_in : float
        [s] the start of the running a_w (the drive's run-in).
    overlay : bool
        Time, speed and running a_w at the top left, the legend at the bottom left (module notes).
    """
    from truckride.render import select_gl_backend

    select_gl_backend()
    import imageio_ffmpeg
    import mediapy
    import mujoco

    fps = positive("fps", fps, "Hz")
    exaggerate = in_range("exaggerate", exaggerate, 0.0, 100.0)
    m, span = _visual_spec_model(sim)
    d = mujoco.MjData(m)
    trace = sim.qpos_trace
    n_frames = len(trace)
    ts = sim.truck_spec
    frame_q = np.array([m.jnt_qposadr[m.joint(n).id] for n in [*ts.bend_joints, *ts.twist_joints]], dtype=np.intp)
    xq = int(m.jnt_qposadr[m.joint("truck_x").id])
    mediapy.set_ffmpeg(imageio_ffmpeg.get_ffmpeg_exe())
    opt = mujoco.MjvOption()
    opt.geomgroup[:] = [1, 1, 1, 1, 0, 0]
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.distance, cam.azimuth, cam.elevation = max(15.0, 1.5 * sim.params.length), -115.0, -14.0
    x_mid = sim.params.length / 2  # the middle of the whole combination
    aw_t = aw = None
    if overlay and signals is not None and "seat_acc_z" in signals.names:
        aw_t, aw = np.asarray(signals.t, dtype=float), running_aw(signals["seat_acc_z"], signals.fs, run_in)
    font = _font(max(12, height // 36))
    legend = ["road: MuJoCo's heightfield (what the tires read), true scale, no vertical exaggeration",
              f"colour: road height about its {DETREND_M:g} m running mean (blue low, red high)"]
    if exaggerate != 1.0:
        legend.append(f"frame bending and twist drawn x{exaggerate:g} (picture only)")
    # atomic: encode into a temporary file beside the target, move it only when complete
    import os
    import tempfile
    from pathlib import Path

    path = Path(path)
    # our temporary-name pattern (truckride._io): a stale one is removed by the next run
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.{os.getpid()}.", suffix=".tmp.mp4",
                               dir=path.parent if str(path.parent) else ".")
    os.close(fd)
    renderer = mujoco.Renderer(m, height, width)
    frames = range(n_frames)
    if progress:
        from tqdm import tqdm

        frames = tqdm(frames, desc="video", unit="frame", leave=False)
    try:
        with mediapy.VideoWriter(tmp, shape=(height, width), fps=fps) as writer:
            for k in frames:
                q = trace[k]
                d.qpos[:] = q
                d.qpos[frame_q] *= exaggerate
                mujoco.mj_kinematics(m, d)
                cam.lookat[:] = [q[xq] + sim.x_start - x_mid, 0.0, 1.1]
                renderer.update_scene(d, cam, opt)
                img = renderer.render()
                if overlay:
                    t = k / fps
                    lines = [f"t = {t:5.2f} s", f"speed {sim.speed * 3.6:.0f} km/h"]
                    if aw is not None:
                        v = aw[min(int(np.searchsorted(aw_t, t)), aw.size - 1)]
                        lines.append("seat a_w (z, Wk): run-in" if not np.isfinite(v)
                                     else f"seat a_w (z, Wk) so far: {v:.3f} m/s^2")
                    img = _decorate(img, lines, legend, 1e3 * span, font)
                writer.add_image(img)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp's file is private; a video is for sharing
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    finally:
        renderer.close()
    return n_frames
