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
