"""What crush's plot tools share: matplotlib without a display (every picture is a PNG written
to a file), and the one way a tool stops on a user's mistake (a one-line message, exit 2)."""
import os
import sys

try:
    import matplotlib
    import numpy  # noqa: F401
except ImportError:  # a python3 without the packages (a user's own): Debian's has them
    if os.path.realpath(sys.executable) != os.path.realpath("/usr/bin/python3") and os.path.exists("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    raise

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (re-exported: `from crush_tools.common import plt`)


def fail(tool, msg, code=2):
    """Stop the tool with 'tool: msg' on stderr and exit status `code` (2: bad input)."""
    print(f"{tool}: {msg}", file=sys.stderr)
    sys.exit(code)


def claim_folder(tool, out, marker, note=""):
    """The rule every folder crush writes follows (docs/reliability.md): `out` is crush's when it
    is absent, empty, or holds crush's `marker` file; a non-empty folder without it is the user's
    and is refused (exit 2), as is anything that is not a directory. Makes the folder and its
    marker; a folder that cannot be made is exit 6 naming it and the reason."""
    import os
    if os.path.lexists(out) and not os.path.isdir(out):
        fail(tool, f"--out {out}: exists and is not a directory: crush will not replace it")
    if os.path.isdir(out) and os.listdir(out) and not os.path.isfile(os.path.join(out, marker)):
        fail(tool, f"--out {out}: exists, is not empty and is not a folder crush wrote (no {marker}): "
                   "crush will not write into it; choose another --out")
    try:
        os.makedirs(out, exist_ok=True)
        with open(os.path.join(out, marker), "w") as f:
            f.write(f"a folder crush wrote: crush may replace what it wrote here, nothing else\n{note}")
    except OSError as e:
        fail(tool, f"--out {out}: cannot write: {e.strerror or e}", code=6)


def bounded_jobs(tool, jobs, where="--jobs"):
    """Concurrent runs: a whole number from 1 to 64 (more would oversubscribe any machine crush's
    users run sweeps on from one process), else exit 2 naming where it came from."""
    if isinstance(jobs, bool) or not isinstance(jobs, int) or not 1 <= jobs <= 64:
        fail(tool, f"{where}: {jobs!r} is not a number of concurrent runs from 1 to 64")
    return jobs


def h5_text(dataset):
    """The text of a crush HDF5 text dataset (stored as an array of chars)."""
    import numpy as np
    v = dataset[()]
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, str):
        return v
    return bytes(np.asarray(v).astype(np.uint8).ravel()).decode()


def free_cores(seconds=0.2):
    """(cores this process may use, cores other processes leave free): /proc/stat sampled over
    `seconds` (Linux; elsewhere every core counts as free)."""
    import os
    import time
    try:
        mine = sorted(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        n = os.cpu_count() or 1
        return n, n

    def sample():
        busy = total = 0
        with open("/proc/stat") as f:
            for line in f:
                if line.startswith("cpu") and line[3:4].isdigit():
                    parts = line.split()
                    if int(parts[0][3:]) not in mine:
                        continue
                    v = [int(x) for x in parts[1:9]]
                    idle = v[3] + v[4]
                    b = v[0] + v[1] + v[2] + v[5] + v[6] + v[7]
                    busy, total = busy + b, total + b + idle
        return busy, total
    try:
        b0, t0 = sample()
        time.sleep(seconds)
        b1, t1 = sample()
    except (OSError, ValueError):
        return len(mine), len(mine)
    if t1 <= t0:
        return len(mine), len(mine)
    others = (b1 - b0) / ((t1 - t0) / len(mine))
    return len(mine), max(1, int(len(mine) - others + 0.5))
