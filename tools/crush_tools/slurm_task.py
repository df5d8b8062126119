"""One task of a crush job array: runs the task's crush command and writes its exit status and
error line (the same line a local run is reported by) to RESULT_<index>.json, atomically.
SIGTERM (scancel, a time limit) is passed on to the run, which checkpoints and stops; the task then
ends with the run's status, and no result is written for a run a signal ended.

usage: python3 -m crush_tools.slurm_task TASKS.json INDEX RESULT_PREFIX"""
import json
import os
import signal
import subprocess
import sys

from crush_tools.scheduler import error_line


def main():
    tasks, index, prefix = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    t = json.load(open(tasks))[index]
    p = subprocess.Popen(t["argv"], stderr=subprocess.PIPE, text=True)

    def forward(signum, frame):
        p.send_signal(signum)
    for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        signal.signal(s, forward)
    _, err = p.communicate()
    sys.stderr.write(err)
    rc = p.returncode if p.returncode >= 0 else 128 - p.returncode
    if rc < 128:  # a run a signal ended has no result: the submitter sends it again
        tmp = f"{prefix}_{index}.json.tmp"
        with open(tmp, "w") as f:
            json.dump(dict(rc=rc, error=error_line(rc, err)), f)
        os.replace(tmp, f"{prefix}_{index}.json")
    return rc


if __name__ == "__main__":
    sys.exit(main())
