"""How crush's Python commands (sweep, calibrate, extract) run crush: each run a child process
that this module knows of, so that an interrupt (Ctrl-C, SIGTERM, a lost terminal) ends every
child that is still running, keeps what finished, and stops with one line and exit 130."""
import os
import signal
import subprocess
import sys
import threading
import time

_live = set()
_lock = threading.Lock()
_stopping = threading.Event()


class Interrupted(Exception):
    """Raised in a worker whose run was ended by the interrupt."""


def run(cmd, env=None):
    """subprocess.run(cmd, capture_output=True, text=True) whose child the interrupt can end."""
    with _lock:  # the check and the start under one lock: no run starts after end_children() looked
        if _stopping.is_set():
            raise Interrupted()
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                             start_new_session=True)  # its own group: the terminal's Ctrl-C reaches us, we end it
        _live.add(p)
    try:
        out, err = p.communicate()
    finally:
        with _lock:
            _live.discard(p)
    if _stopping.is_set():
        raise Interrupted()
    return subprocess.CompletedProcess(cmd, p.returncode, out, err)


def end_children(grace=10.0):
    """SIGTERM to every live child (a crush run writes its checkpoint and partial outputs and
    stops), then SIGKILL to any still running after `grace` seconds."""
    with _lock:
        _stopping.set()
        live = list(_live)
    for p in live:
        try:
            p.send_signal(signal.SIGTERM)
        except OSError:
            pass
    deadline = time.monotonic() + grace
    for p in live:
        try:
            p.wait(timeout=max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()
    return len(live)


def on_sigterm():
    """SIGINT, SIGTERM and SIGHUP raise KeyboardInterrupt in the main thread (SIGINT too when the
    shell that started the command in the background had it ignored)."""
    def handler(signum, frame):
        raise KeyboardInterrupt()
    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        try:
            signal.signal(s, handler)
        except (ValueError, OSError):
            pass


def interrupted(tool, what):
    """End the children and stop: one line on stderr, exit 130."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl-C must not cut the clean-up short
    n = end_children()
    print(f"{tool}: interrupted: {what}" + (f" ({n} running run{'s' if n != 1 else ''} ended)" if n else ""),
          file=sys.stderr, flush=True)
    os._exit(130)  # worker threads may still be waiting on futures: leave now, nothing left to do
