"""Figures of uavcosim's recorded outputs (docs/figures.md).

Every module reads only what a run or a sweep wrote (docs/outputs.md, docs/sweeps.md) and never runs
anything. uavcosim_plot.py, beside this package, is the command line (`uavcosim plot DIR` calls it).
"""
