"""What crush's plot tools share: matplotlib without a display (every picture is a PNG written
to a file), and the one way a tool stops on a user's mistake (a one-line message, exit 2)."""
import sys

import matplotlib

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
