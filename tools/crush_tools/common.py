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


def read_spec_text(tool, path, limit=16 << 20):
    """A spec file's text: a regular file (not a FIFO, a device or /dev/zero) of at most `limit`
    bytes, in UTF-8; anything else is exit 2 naming the file and why."""
    import stat
    try:
        st = os.stat(path)
    except OSError as e:
        fail(tool, f"{path}: cannot read the spec: {e.strerror or e}")
    if not stat.S_ISREG(st.st_mode):
        fail(tool, f"{path}: not a regular file (a spec is a YAML file)")
    if st.st_size > limit:
        fail(tool, f"{path}: {st.st_size} bytes: a spec is at most {limit >> 20} MB")
    try:
        with open(path, "rb") as f:
            raw = f.read(limit + 1)
    except OSError as e:
        fail(tool, f"{path}: cannot read the spec: {e.strerror or e}")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as e:
        line = raw[:e.start].count(b"\n") + 1
        fail(tool, f"{path}:{line}: not UTF-8 text (byte {e.start})")


def load_spec_yaml(tool, path):
    """A spec's YAML, as PyYAML's safe loader reads it, except that a key given twice in one map is
    exit 2 at file:line (as decks are), and so is anything that is not YAML."""
    import yaml

    class Loader(yaml.SafeLoader):
        pass

    def mapping(loader, node, deep=False):
        seen = {}
        for k, _ in node.value:
            key = loader.construct_object(k, deep=deep)
            try:
                hash(key)
            except TypeError:
                fail(tool, f"{path}:{k.start_mark.line + 1}: a map key must be a plain value")
            if key in seen:
                fail(tool, f"{path}:{k.start_mark.line + 1}: key '{key}' given twice in one map "
                           f"(first at line {seen[key]})")
            seen[key] = k.start_mark.line + 1
        return loader.construct_mapping(node, deep=deep)
    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, mapping)
    text = read_spec_text(tool, path)
    try:
        return yaml.load(text, Loader=Loader)
    except yaml.YAMLError as e:
        fail(tool, f"{path}: not a YAML spec: {str(e).splitlines()[0] if str(e) else e}")
    except (RecursionError, MemoryError):
        fail(tool, f"{path}: nested too deeply or too large to read")


def check_snapshot(h, path, tool):
    """A crush snapshot's shapes before anything large is read: coordinates (N, 2), connectivity
    (Z, 4) with every id in [0, N), every other dataset N or Z long (or small); exit 2 naming the file
    otherwise (a crafted or truncated file must not make a reader allocate gigabytes or index wild)."""
    import numpy as np
    try:
        c, q = h["coordinates"], h["connectivity"]
    except KeyError as e:
        fail(tool, f"{path}: not a crush snapshot (no {e})")
    if len(c.shape) != 2 or c.shape[1] != 2 or len(q.shape) != 2 or q.shape[1] != 4:
        fail(tool, f"{path}: not a 2D quadrilateral snapshot (coordinates {c.shape}, connectivity {q.shape})")
    n, z = c.shape[0], q.shape[0]
    if n == 0 or z == 0 or n > 4 * z + 4 * 10 ** 6 or z > 10 ** 9:
        fail(tool, f"{path}: {n} nodes for {z} zones: not a mesh crush writes")
    for k in h:
        d = h[k]
        if hasattr(d, "shape") and d.shape and d.shape[0] not in (n, z) and d.size > 64 * 1024 * 1024:
            fail(tool, f"{path}: dataset {k} of {d.shape} is neither per node ({n}) nor per zone ({z})")
    verify_checksums(h, path, tool)
    conn = q[:]
    if conn.min() < 0 or conn.max() >= n:
        fail(tool, f"{path}: connectivity holds node ids outside [0, {n}) ({conn.min()} .. {conn.max()})")
    return conn


_unverified_said = set()


def verify_checksums(h, path, tool):
    """Every dataset of a file crush wrote against the checksums it carries, by `crush verify`
    (FNV-1a over each dataset's bytes: C++, where Python would take minutes on a large snapshot).
    Exit 2 naming the dataset on a mismatch. A file with no checksums (not written by crush run,
    e.g. revolve's output) is read as it is, and said so once."""
    import shutil
    import subprocess
    if "checksums" not in h:
        if tool not in _unverified_said:
            _unverified_said.add(tool)
            print(f"{tool}: note: {path} carries no checksums (not written by crush run): read unverified",
                  file=sys.stderr)
        return
    exe = os.environ.get("CRUSH_EXE") or shutil.which("crush")
    if not exe:
        if tool not in _unverified_said:
            _unverified_said.add(tool)
            print(f"{tool}: note: no crush executable to verify checksums with (set CRUSH_EXE): "
                  f"{path} read unverified", file=sys.stderr)
        return
    try:
        p = subprocess.run([exe, "verify", path], capture_output=True, text=True)
    except OSError as e:
        fail(tool, f"cannot run {exe} verify: {e.strerror or e}")
    if p.returncode != 0:
        lines = [l for l in p.stderr.strip().splitlines() if l.strip()]
        fail(tool, lines[-1].replace("crush verify: ", "") if lines else f"{path}: fails its checksums")


def run_main(tool, main):
    """Run a tool's main: a file that cannot be read or is not what the tool reads is exit 2 with
    one line naming it, never a traceback."""
    import errno
    try:
        code = main()
    except OSError as e:
        where = getattr(e, "filename", None)
        if e.errno in (errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EACCES, errno.EPERM, errno.EFBIG):
            fail(tool, f"cannot write {where or 'an output'}: {e.strerror or e}", code=6)
        fail(tool, f"{where + ': ' if where else ''}cannot read its input: {e.strerror or e}")
    except (ValueError, IndexError, KeyError) as e:
        fail(tool, f"cannot read its input: {type(e).__name__}: {e}")
    sys.exit(code or 0)
