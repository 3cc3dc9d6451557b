"""What every figure shares: the Agg backend, reproducible files, colours, and atomic saving.

Reproducible means the same outputs give byte-identical PNG and SVG files: matplotlib's SVG ids are
hashes salted with svg.hashsalt (random by default), and both formats carry a date and matplotlib's
version unless told otherwise. Text is drawn as paths so that an SVG looks the same without the fonts.
"""

import os

import matplotlib

matplotlib.use("Agg")  # no display; must precede pyplot

import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

# The class colours of every figure: premium and regular users are told apart the same way throughout.
CLASS_COLOURS = {"premium": "#c0392b", "regular": "#1f6fb4"}
CLASSES = ("premium", "regular")

# UAV markers are coloured by channel. Channel 0, the default that regular users share, is dark grey;
# the others cycle through colours kept away from the two class colours.
_CHANNEL_COLOURS = ("#4d4d4d", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2", "#bcbd22",
                    "#7f7f7f", "#00429d")

# Lines of a sweep's second axis.
SERIES_COLOURS = ("#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666",
                  "#1f78b4", "#b15928")

FAILURE_COLOUR = "#111111"
NETWORK_COLOUR = "#d5d5d5"
TRAJECTORY_COLOUR = "#555555"

PNG_DPI = 110


def channel_colour(channel):
    return _CHANNEL_COLOURS[int(channel) % len(_CHANNEL_COLOURS)]


def series_colour(index):
    return SERIES_COLOURS[index % len(SERIES_COLOURS)]


def configure():
    rc = matplotlib.rcParams
    rc["svg.hashsalt"] = "uavcosim"
    rc["svg.fonttype"] = "path"
    rc["font.size"] = 9
    rc["axes.titlesize"] = 9
    rc["axes.labelsize"] = 9
    rc["legend.fontsize"] = 8
    rc["xtick.labelsize"] = 8
    rc["ytick.labelsize"] = 8
    rc["axes.grid"] = True
    rc["grid.color"] = "#e6e6e6"
    rc["grid.linewidth"] = 0.6
    rc["axes.axisbelow"] = True
    rc["savefig.facecolor"] = "white"
    rc["figure.facecolor"] = "white"


# Metadata that would differ between two plots of the same outputs (date, matplotlib's version) is left
# out; None removes a key matplotlib would otherwise fill in.
_METADATA = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None}}


def partial_path(final_path):
    """Where a figure is written before it is complete: a hidden name in the same folder (so the rename
    is atomic), with the format's extension last so that writers that go by it (ffmpeg) still can."""
    folder, name = os.path.split(final_path)
    stem, ext = os.path.splitext(name)
    return os.path.join(folder, f".{stem}.partial{ext}")


def publish(partial, final_path):
    os.replace(partial, final_path)


def discard(partial):
    try:
        os.remove(partial)
    except FileNotFoundError:
        pass


def remove_earlier(figures_dir, names):
    """Removes an earlier plot's files of a figure before it is drawn again, so that a plot that fails
    leaves that figure missing rather than showing the earlier data as if it were this plot's."""
    for name in names:
        discard(os.path.join(figures_dir, name))


def save(fig, figures_dir, name):
    """Writes NAME.png and NAME.svg into figures_dir, each through a partial file and a rename, so a
    failed plot never leaves a half-written figure under a final name. Returns the paths written."""
    written = []
    try:
        for ext in ("png", "svg"):
            final_path = os.path.join(figures_dir, f"{name}.{ext}")
            partial = partial_path(final_path)
            try:
                fig.savefig(partial, format=ext, dpi=PNG_DPI, metadata=_METADATA[ext])
            except BaseException:
                discard(partial)
                raise
            publish(partial, final_path)
            written.append(final_path)
            # The first format's draw has laid the figure out; the next ones keep that layout rather
            # than compute it again (constrained layout is a third of the time of a figure).
            fig.set_layout_engine("none")
    finally:
        plt.close(fig)
    return written
