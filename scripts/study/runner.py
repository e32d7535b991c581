# Runs the btfcut tools for the accuracy-vs-time study: one process per step, its log in the
# output folder, its --report read back; a failing step raises with the tail of its log.
import json
import os
import subprocess
import threading
import time
from concurrent.futures import ThreadPoolExecutor


class StepError(RuntimeError):
    pass


class Tools:
    def __init__(self, build_dir, out_dir, timeout):
        self.bin = os.path.join(build_dir, "bin")
        self.logs = os.path.join(out_dir, "logs")
        self.timeout = timeout
        os.makedirs(self.logs, exist_ok=True)
        self.env = dict(os.environ)
        self.env.setdefault("BTFCUT_TEMP_DIR", os.path.join(out_dir, "tmp"))
        self.cpu_seconds = {}  # step name -> CPU seconds of its process

    def path(self, tool):
        return os.path.join(self.bin, tool)

    def exists(self, tool):
        return os.access(self.path(tool), os.X_OK)

    def run(self, name, tool, args, stdout_file=None):
        """Runs bin/tool with args; returns the wall seconds. The log goes to logs/name.log."""
        log = os.path.join(self.logs, name + ".log")
        cmd = [self.path(tool)] + [str(a) for a in args]
        start = time.monotonic()
        with open(log, "w") as err:
            out = open(stdout_file, "w") if stdout_file else err
            try:
                process = subprocess.Popen(cmd, stdout=out, stderr=err, env=self.env)
                timer = threading.Timer(self.timeout, process.kill)
                timer.start()
                # wait4: this child's own CPU time (all its threads, PoCL's included), which the
                # load of the shared machine changes far less than the wall-clock time
                _, status, usage = os.wait4(process.pid, 0)
                process.returncode = os.waitstatus_to_exitcode(status)
                timed_out = not timer.is_alive()
                timer.cancel()
                rc = "timeout" if timed_out else process.returncode
                self.cpu_seconds[name] = usage.ru_utime + usage.ru_stime
            finally:
                if stdout_file:
                    out.close()
        seconds = time.monotonic() - start
        if rc != 0:
            with open(log) as f:
                tail = f.read()[-1500:]
            raise StepError(f"{name}: {' '.join(cmd)} exited {rc}\n{tail}")
        return seconds

    def run_report(self, name, tool, args, report, options_first=False):
        """Runs with --report and returns (wall seconds, the parsed report). options_first: the
        common options go before args (tools with subcommands take them there)."""
        common = ["--report", report, "--quiet", "--no-log-file"]
        seconds = self.run(name, tool, common + list(args) if options_first else list(args) + common)
        with open(report) as f:
            return seconds, json.load(f)


def parallel(jobs, workers):
    """Runs the callables in `jobs` on `workers` threads (each job runs a process); returns their
    results in order; the first exception is raised after every job has finished."""
    with ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
        futures = [pool.submit(j) for j in jobs]
        results, error = [], None
        for f in futures:
            try:
                results.append(f.result())
            except Exception as e:  # keep the others running, report the first
                results.append(None)
                error = error or e
    if error:
        raise error
    return results
