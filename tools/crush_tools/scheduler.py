"""Where crush's sweeps and calibrations run their crush runs: `local` (N at a time on this
machine, each a child process; the default) or `slurm` (an sbatch job array, one task a run,
waited on with squeue and scontrol, cancelled with scancel). Both give each run the same
command line and record its exit status and error line the same way, so a sweep or calibration
writes the same files whichever ran it.

The state of an output folder: OUT/.crush_lock (held while a sweep or calibration writes there:
a second one is refused), OUT/runs_done.json (each finished run's command line and result: a run
whose command is unchanged and finished is never run again when the same command is given the
same --out) and, with Slurm, OUT/slurm/ (the job script, the task list, each task's log and
result, the live job's id)."""
import concurrent.futures as cf
import fcntl
import json
import os
import shlex
import subprocess
import sys
import time

from crush_tools import runner
from crush_tools.common import fail


def error_line(rc, stderr):
    """The line a failed run is reported by: its last line that is not Kokkos' or OpenMP's advice."""
    if rc == 0:
        return ""
    lines = [l for l in stderr.splitlines() if l.strip() and "Kokkos" not in l and "OMP_" not in l]
    return lines[-1] if lines else f"exit {rc}"


class Lock:
    """OUT/.crush_lock, held (flock) while this process writes into OUT."""

    def __init__(self, tool, out):
        self.path = os.path.join(out, ".crush_lock")
        self.f = open(self.path, "a+")
        try:
            fcntl.flock(self.f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            self.f.seek(0)
            who = self.f.read().strip() or "another process"
            fail(tool, f"--out {out}: {who} is writing into it now; wait for it to finish or choose another --out")
        self.f.seek(0)
        self.f.truncate()
        self.f.write(f"{tool} (pid {os.getpid()} on {os.uname().nodename})\n")
        self.f.flush()


class Done:
    """OUT/runs_done.json: {run dir: {"argv": [...], "rc": 0, "error": ""}} of the finished runs."""

    def __init__(self, out):
        self.path = os.path.join(out, "runs_done.json")
        try:
            self.d = json.load(open(self.path))
        except (OSError, ValueError):
            self.d = {}

    def lookup(self, task):
        r = self.d.get(task["dir"])
        if r and r.get("argv") == task["argv"] and r.get("rc") == 0 and os.path.isfile(os.path.join(task["dir"], "summary.json")):
            return 0, ""
        return None

    def record(self, task, rc, err):
        self.d[task["dir"]] = dict(argv=task["argv"], rc=rc, error=err)
        tmp = self.path + ".tmp"
        with open(tmp, "w") as f:
            json.dump(self.d, f, indent=1)
        os.replace(tmp, self.path)


class Local:
    name = "local"

    def __init__(self, tool, jobs):
        self.tool, self.jobs = tool, jobs

    def run(self, tasks, on_done):
        """Run every task (a dict with argv, dir, threads); on_done(task, rc, err) as each ends."""
        def one(t):
            env = dict(os.environ)
            if t.get("threads"):
                env["OMP_NUM_THREADS"] = str(t["threads"])
            try:
                p = runner.run(t["argv"], env=env)
            except runner.Interrupted:
                return t, 130, "interrupted"
            return t, p.returncode, error_line(p.returncode, p.stderr)
        pool = cf.ThreadPoolExecutor(max_workers=self.jobs)
        try:
            for f in cf.as_completed([pool.submit(one, t) for t in tasks]):
                on_done(*f.result())
        except BaseException:  # an interrupt: the children first, or the workers would wait on them
            runner.end_children()
            raise
        finally:
            pool.shutdown(wait=False, cancel_futures=True)


class Slurm:
    """One sbatch job array per call of run(): task i runs tasks[i] through crush_tools.slurm_task,
    which writes OUT/slurm/result_<job>_<i>.json. A task that ends without a result (cancelled,
    killed, past its time limit) or killed by a signal is submitted again, at most `retries` times."""
    name = "slurm"

    def __init__(self, tool, out, opts):
        self.tool, self.dir = tool, os.path.join(os.path.abspath(out), "slurm")
        self.o = opts  # partition, account, time, extra (list of #SBATCH lines), retries, poll
        os.makedirs(os.path.join(self.dir, "logs"), exist_ok=True)
        for exe in ("sbatch", "squeue", "scancel"):
            if not any(os.access(os.path.join(p, exe), os.X_OK) for p in os.environ.get("PATH", "").split(os.pathsep)):
                fail(tool, f"--scheduler slurm: '{exe}' is not on PATH (Slurm's client tools; or use --scheduler local)")
        self.n = 0

    def submit(self, tasks, label):
        self.n += 1
        tag = f"{self.n:03d}"
        tfile = os.path.join(self.dir, f"tasks_{tag}.json")
        json.dump([dict(argv=t["argv"], threads=t.get("threads") or 1) for t in tasks], open(tfile, "w"), indent=1)
        threads = max(t.get("threads") or 1 for t in tasks)
        tools = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        lines = ["#!/bin/bash", f"#SBATCH --job-name=crush-{label}", f"#SBATCH --array=0-{len(tasks) - 1}",
                 f"#SBATCH --cpus-per-task={threads}", "#SBATCH --ntasks=1",
                 f"#SBATCH --output={os.path.join(self.dir, 'logs', f'task_{tag}_%a.log')}"]
        for k in ("partition", "account", "time"):
            if self.o.get(k):
                lines.append(f"#SBATCH --{k}={self.o[k]}")
        for extra in self.o.get("extra") or []:
            lines.append(extra if extra.startswith("#SBATCH") else f"#SBATCH {extra}")
        lines += [f"export OMP_NUM_THREADS={threads}", "export OMP_PROC_BIND=false",
                  f"export PYTHONPATH={shlex.quote(tools)}${{PYTHONPATH:+:$PYTHONPATH}}",
                  f"exec {shlex.quote(sys.executable)} -m crush_tools.slurm_task {shlex.quote(tfile)} "
                  f"\"$SLURM_ARRAY_TASK_ID\" {shlex.quote(os.path.join(self.dir, f'result_{tag}'))}"]
        script = os.path.join(self.dir, f"job_{tag}.sh")
        with open(script, "w") as f:
            f.write("\n".join(lines) + "\n")
        p = subprocess.run(["sbatch", "--parsable", script], capture_output=True, text=True)
        if p.returncode != 0:
            fail(self.tool, f"sbatch refused {script}: {p.stderr.strip() or p.stdout.strip()}", code=4)
        job = p.stdout.strip().split(";")[0]
        json.dump(dict(job=job, script=script, tasks=tfile), open(os.path.join(self.dir, "live_job.json"), "w"))
        return job, tag

    def states(self, job):
        """{array index: state} of the job's tasks Slurm still lists (pending, running, ...)."""
        p = subprocess.run(["squeue", "-h", "-r", "-j", job, "-o", "%K %T"], capture_output=True, text=True)
        out = {}
        for line in p.stdout.splitlines():
            parts = line.split()
            if len(parts) == 2 and parts[0].isdigit():
                out[int(parts[0])] = parts[1]
        return out

    def run(self, tasks, on_done, label="runs"):
        pending = list(range(len(tasks)))
        tries = {i: 0 for i in pending}
        retries = int(self.o.get("retries", 2))
        poll = float(self.o.get("poll", 2.0))
        finished = 0
        while pending:
            job, tag = self.submit([tasks[i] for i in pending], label)
            print(f"{self.tool}: slurm job {job}: {len(pending)} task{'s' if len(pending) > 1 else ''} submitted", flush=True)
            left, again, last = dict(enumerate(pending)), [], None
            try:
                while left:
                    live = self.states(job)
                    for k in list(left):
                        if k in live:
                            continue  # pending, running or completing
                        try:
                            r = json.load(open(os.path.join(self.dir, f"result_{tag}_{k}.json")))
                        except (OSError, ValueError):
                            r = None  # gone from the queue without a result: cancelled, killed, out of time
                        i = left.pop(k)
                        if r is None:
                            why = "ended by Slurm (cancelled, killed or out of time)"
                            if tries[i] < retries:
                                tries[i] += 1
                                again.append(i)
                                print(f"{self.tool}: task {k} of slurm job {job} failed: {why}; submitted again "
                                      f"({tries[i]} of {retries})", flush=True)
                                continue
                            r = dict(rc=1, error=f"failed under Slurm: {why}, {retries + 1} times")
                        finished += 1
                        on_done(tasks[i], r["rc"], r["error"])
                    running = sum(1 for k in left if live.get(k) == "RUNNING")
                    now = (finished, running, len(left) - running, len(again))
                    if now != last:
                        print(f"{self.tool}: slurm job {job}: {now[0]} of {len(tasks)} done, {now[1]} running, "
                              f"{now[2]} waiting, {now[3]} to submit again", flush=True)
                        last = now
                    if left:
                        time.sleep(poll)
            except BaseException:
                subprocess.run(["scancel", job], capture_output=True)
                raise
            pending = again
        try:
            os.remove(os.path.join(self.dir, "live_job.json"))
        except OSError:
            pass


def make(tool, kind, out, jobs, opts):
    if kind == "local":
        return Local(tool, jobs)
    if kind == "slurm":
        return Slurm(tool, out, opts)
    fail(tool, f"--scheduler {kind}: local or slurm")


def add_arguments(ap):
    ap.add_argument("--scheduler", choices=["local", "slurm"], default=None,
                    help="where the runs run: local (default: --jobs at a time here) or slurm (an sbatch job array)")
    ap.add_argument("--partition", default=None, help="slurm: the partition (#SBATCH --partition)")
    ap.add_argument("--account", default=None, help="slurm: the account (#SBATCH --account)")
    ap.add_argument("--time-limit", default=None, help="slurm: each task's time limit (#SBATCH --time, e.g. 00:30:00)")
    ap.add_argument("--retries", type=int, default=None,
                    help="slurm: how often a task Slurm ended (cancelled, killed, out of time) is submitted again (default 2)")


def options(a, spec_section, tool, where):
    """The scheduler and its options: the flags over the spec's `scheduler` section."""
    sec = spec_section or {}
    if not isinstance(sec, dict):
        sec = {"type": sec}
    allowed = {"type", "partition", "account", "time", "sbatch", "retries", "poll"}
    bad = set(sec) - allowed
    if bad:
        fail(tool, f"{where}: scheduler: unknown key '{sorted(bad)[0]}' (allowed: {', '.join(sorted(allowed))})")
    kind = a.scheduler or sec.get("type", "local")
    if kind not in ("local", "slurm"):
        fail(tool, f"{where}: scheduler: type '{kind}': local or slurm")
    extra = sec.get("sbatch") or []
    if not isinstance(extra, list) or not all(isinstance(x, str) for x in extra):
        fail(tool, f"{where}: scheduler: sbatch: a list of #SBATCH lines")
    opts = dict(partition=a.partition or sec.get("partition"), account=a.account or sec.get("account"),
                time=a.time_limit or sec.get("time"), extra=extra,
                retries=a.retries if a.retries is not None else sec.get("retries", 2), poll=sec.get("poll", 2.0))
    if not isinstance(opts["retries"], int) or not 0 <= opts["retries"] <= 100:
        fail(tool, f"{where}: scheduler: retries: a whole number from 0 to 100")
    return kind, opts
