#!/usr/bin/env python3
"""Runs one command and samples its resident memory (VmRSS) every PERIOD seconds: whether a long run's
memory stays flat (docs/performance.md, Memory). Prints the wall time, the peak RSS (the process's own
rusage) and about 24 samples "t:MiB".

    scripts/rss-over-time.py PERIOD COMMAND [ARGS...]
    scripts/rss-over-time.py 2 build/release/cosim/uavcosim run routes/city/city-100k.toml --out out/100k --quiet
"""
import os
import subprocess
import sys
import time


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    period = float(sys.argv[1])
    cmd = sys.argv[2:]
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    samples = []
    while True:
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
        if pid:
            break
        try:
            with open(f"/proc/{proc.pid}/status") as f:
                for line in f:
                    if line.startswith("VmRSS:"):
                        samples.append((time.perf_counter() - start, int(line.split()[1]) / 1024))
        except FileNotFoundError:
            pass
        time.sleep(period)
    code = os.waitstatus_to_exitcode(status)
    print(f"wall {time.perf_counter() - start:.2f} s, exit {code}, peak RSS {usage.ru_maxrss / 1024:.0f} MiB")
    print(" ".join(f"{t:.0f}s:{m:.0f}" for t, m in samples[:: max(1, len(samples) // 24)]))
    return code


if __name__ == "__main__":
    sys.exit(main())
