"""The map over time: one frame per recorded users.csv time (every k-th when there are more than
MAX_FRAMES), as H.264 MP4 through Debian's ffmpeg, or as a GIF (Pillow) where ffmpeg is missing.

Each frame is the map panel of map_figure.py moved to that time. The street network, the axes and the
legend are drawn once; a frame redraws only what moves (the crowd, the UAVs, their trajectories and
labels, the title) over that background and hands the pixels to the encoder. matplotlib's
FFMpegWriter would draw the whole figure again for every frame (savefig), about three times slower.
"""

import math
import os
import shutil
import subprocess

import matplotlib.pyplot as plt
import numpy as np

from . import map_figure, network, style
from .outputs import PlotError

MAX_FRAMES = 300
FRAMES_PER_S = 10
ANIMATION_DPI = 100
# A GIF keeps every frame in memory until it is written: fewer and smaller ones.
GIF_MAX_FRAMES = 150
GIF_DPI = 70


def frame_times(run, max_frames):
    times = map_figure.recorded_times(run)
    stride = max(1, math.ceil(times.size / max_frames))
    chosen = times[::stride]
    if chosen[-1] != times[-1]:
        chosen = np.append(chosen, times[-1])  # the last frame is the end of the run
    return chosen


def find_ffmpeg():
    """ffmpeg's path, or None. UAVCOSIM_FFMPEG names another one (or a missing one, to get the GIF)."""
    return shutil.which(os.environ.get("UAVCOSIM_FFMPEG", "ffmpeg"))


class _Mp4:
    """Raw RGBA frames piped into ffmpeg, encoded as H.264 (yuv420p, which every player reads)."""

    def __init__(self, ffmpeg, path, width_px, height_px):
        # bitexact: no encoder version in the container, so the same frames give the same file.
        command = [ffmpeg, "-nostdin", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgba",
                   "-s", f"{width_px}x{height_px}", "-r", str(FRAMES_PER_S), "-i", "pipe:0", "-an",
                   "-c:v", "libx264", "-preset", "veryfast", "-crf", "26", "-pix_fmt", "yuv420p",
                   "-threads", "2", "-movflags", "+faststart", "-fflags", "+bitexact", "-flags:v", "+bitexact",
                   "-map_metadata", "-1", "-f", "mp4", path]
        self.process = subprocess.Popen(command, stdin=subprocess.PIPE, stderr=subprocess.PIPE)

    def add(self, rgba):
        try:
            self.process.stdin.write(rgba.tobytes())
        except BrokenPipeError:
            self.close()  # raises with ffmpeg's message

    def close(self):
        try:
            self.process.stdin.close()
        except BrokenPipeError:
            pass
        message = self.process.stderr.read().decode(errors="replace").strip()
        if self.process.wait() != 0:
            raise PlotError(f"ffmpeg failed ({message or 'no message'})")

    def abort(self):
        self.process.kill()
        self.process.wait()


class _Gif:
    """Frames reduced to a palette as they come (an RGBA frame is 4 bytes a pixel), written at the end."""

    def __init__(self, path):
        from PIL import Image  # noqa: PLC0415  (Debian's python3-matplotlib depends on python3-pil)
        self.image = Image
        self.path = path
        self.frames = []

    def add(self, rgba):
        self.frames.append(self.image.fromarray(rgba[:, :, :3]).quantize(colors=128, method=self.image.Quantize.MEDIANCUT))

    def close(self):
        self.frames[0].save(self.path, format="GIF", save_all=True, append_images=self.frames[1:],
                            duration=int(1000 / FRAMES_PER_S), loop=0)

    def abort(self):
        self.frames = []


def animate(run, figures_dir):
    """map.mp4 (or map.gif without ffmpeg). Returns (path written, frames)."""
    style.remove_earlier(figures_dir, ["map.mp4", "map.gif"])
    ffmpeg = find_ffmpeg()
    times = frame_times(run, MAX_FRAMES if ffmpeg else GIF_MAX_FRAMES)
    dpi = ANIMATION_DPI if ffmpeg else GIF_DPI
    frame = map_figure.frame_of(run)
    lanes = network.lanes_in_frame(run, frame)
    fig, (panel,) = map_figure.make_figure(run, lanes, frame, 1, figure_width_in=8.0)
    # H.264 in yuv420p needs an even number of pixels each way.
    width_in, height_in = fig.get_size_inches()
    width_px, height_px = 2 * round(width_in * dpi / 2), 2 * round(height_in * dpi / 2)
    fig.set_dpi(dpi)
    fig.set_size_inches(width_px / dpi, height_px / dpi)
    # The layout is computed once, at the first frame, then frozen: otherwise the title's changing text
    # would move the axes from frame to frame.
    panel.show(float(times[0]))
    fig.canvas.draw()
    fig.set_layout_engine("none")
    panel.fit_frame_to_axes()
    moving = panel.moving_artists()
    for artist in moving:
        artist.set_animated(True)  # left out of the background
    fig.canvas.draw()
    background = fig.canvas.copy_from_bbox(fig.bbox)

    final_path = os.path.join(figures_dir, "map.mp4" if ffmpeg else "map.gif")
    partial = style.partial_path(final_path)
    sink = _Mp4(ffmpeg, partial, width_px, height_px) if ffmpeg else _Gif(partial)
    try:
        for t_s in times:
            fig.canvas.restore_region(background)
            panel.show(float(t_s))
            for artist in moving:
                fig.draw_artist(artist)
            sink.add(np.asarray(fig.canvas.buffer_rgba()))
        sink.close()
    except BaseException:
        sink.abort()
        style.discard(partial)
        raise
    finally:
        plt.close(fig)
    style.publish(partial, final_path)
    return final_path, int(times.size)

