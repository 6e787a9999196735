"""Run Strata, alone or under mpiexec.

  command(strata, prm, np, mpiexec, sets, args)   the command line
  environment()                                   the environment of a run
  run(...)                                        run to the end, capture the output
  start(...)                                      start a run (subprocess.Popen)
  Strata.from_args(a).run(...)                    the same with the options of a
                                                  parsed command line (options.py)
  setup_line(stdout), message(text)               what a run says

A failed run raises StrataError (StrataTimeout when it did not end in time)
whose text names the command, the exit status and Strata's own message.
"""

import functools
import os
import shlex
import signal
import subprocess

from . import statistics


class StrataError(RuntimeError):
    """A run that failed: its command, exit status and output in the text;
    the output also as .stdout and .stderr."""

    def __init__(self, text, stdout="", stderr=""):
        super().__init__(text)
        self.stdout = stdout
        self.stderr = stderr


class StrataTimeout(StrataError):
    """A run that did not end within its timeout (it was killed)."""


@functools.lru_cache(maxsize=None)
def is_open_mpi(mpiexec):
    """Whether @p mpiexec is Open MPI's (asked once per name with --version)."""
    try:
        p = subprocess.run([mpiexec, "--version"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.SubprocessError):
        return False
    return "Open MPI" in p.stdout + p.stderr or "OpenRTE" in p.stdout + p.stderr


def mpiexec_options(mpiexec):
    """The options Open MPI's mpiexec needs here: --oversubscribe (more
    ranks than cores, on a 2-core machine) and, for root, --allow-run-as-root.
    None for another MPI (environment() carries the same for Open MPI)."""
    if not is_open_mpi(mpiexec):
        return []
    options = ["--oversubscribe"]
    if os.geteuid() == 0:
        options.insert(0, "--allow-run-as-root")
    return options


def command(strata, prm, np=1, mpiexec="mpiexec", sets=(), args=()):
    """The command line: `strata PRM --set S ... ARGS`, under `mpiexec -n NP`
    when @p np > 1. @p sets are "Subsection/Name=value" overrides; @p args
    further arguments (e.g. --resume)."""
    cmd = [strata, prm]
    for s in sets:
        cmd += ["--set", s]
    cmd += list(args)
    if np > 1:
        cmd = [mpiexec] + mpiexec_options(mpiexec) + ["-n", str(np)] + cmd
    return cmd


def environment():
    """The environment of a run: this one, with Open MPI allowed to run as
    root and with more ranks than cores, and without mpiexec's two idle
    seconds after a rank's non-zero exit (as tests/CMakeLists.txt sets it)."""
    env = dict(os.environ)
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    env.setdefault("OMPI_MCA_odls_base_sigkill_timeout", "0")
    return env


def _require(strata):
    if not os.path.exists(strata):
        raise StrataError("no strata executable at %s (build it, or give --strata)" % strata)


def message(text):
    """The line in which Strata says why it stopped ('strata: error: ...');
    else the last line of @p text; '' for no text."""
    lines = [l for l in text.splitlines() if l.strip()]
    return next((l for l in lines if l.startswith("strata:")), lines[-1] if lines else "")


def setup_line(stdout):
    """The start-up line ('Strata: 2D, ... cells, ... DoFs, ...') of a run's
    output; StrataError if there is none."""
    line = next((l for l in stdout.splitlines() if l.startswith("Strata:")), None)
    if line is None:
        raise StrataError("no start-up line 'Strata: ...' in the output:\n" + stdout[-2000:])
    return line


def _status(returncode):
    if returncode < 0:
        try:
            return "killed by %s" % signal.Signals(-returncode).name
        except ValueError:
            return "killed by signal %d" % -returncode
    return "exit status %d" % returncode


def _stop(process, mpi):
    """Stop a run that took too long: SIGTERM first under mpiexec (which
    passes it on to the ranks and ends them), SIGKILL after 10 s or at once
    for strata alone. The output so far, read for at most 5 s more (a
    process that outlived the run may hold the pipes open)."""
    if mpi:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            pass
    process.kill()
    try:
        return process.communicate(timeout=5)
    except subprocess.TimeoutExpired as e:
        return tuple(x.decode("utf-8", errors="replace") if isinstance(x, bytes) else x or ""
                     for x in (e.stdout, e.stderr))


def run(strata, prm, np=1, mpiexec="mpiexec", sets=(), args=(), check=True, timeout=None,
        cwd=None, prefix=()):
    """Run strata to its end and return the subprocess.CompletedProcess
    (stdout and stderr as text). @p prefix goes before the command (e.g.
    prlimit). With @p check, a non-zero exit raises StrataError naming the
    command, the exit status and Strata's message, with the end of the
    output. A run still going after @p timeout seconds is stopped (under
    mpiexec with SIGTERM first, which mpiexec passes on to the ranks, then
    SIGKILL) and raises StrataTimeout with the output so far."""
    _require(strata)
    cmd = list(prefix) + command(strata, prm, np, mpiexec, sets, args)
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          encoding="utf-8", errors="replace", env=environment(),
                          cwd=cwd) as process:
        try:
            stdout, stderr = process.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            stdout, stderr = _stop(process, np > 1)
            raise StrataTimeout("strata did not end within %g s (stopped): %s"
                                % (timeout, shlex.join(cmd)), stdout, stderr) from None
        except BaseException:  # e.g. KeyboardInterrupt: leave no run behind
            process.kill()
            raise
    p = subprocess.CompletedProcess(cmd, process.returncode, stdout, stderr)
    if check and p.returncode != 0:
        raise StrataError("strata failed (%s): %s\n  %s\n--- end of stdout:\n%s\n--- end of stderr:\n%s"
                          % (_status(p.returncode), shlex.join(cmd),
                             message(p.stderr) or message(p.stdout),
                             p.stdout[-3000:], p.stderr[-3000:]), p.stdout, p.stderr)
    return p


def start(strata, prm, np=1, mpiexec="mpiexec", sets=(), args=(), **popen):
    """Start strata and return the subprocess.Popen; @p popen go to Popen
    (stdout, stderr, text, start_new_session, ...); the environment is
    environment()."""
    _require(strata)
    popen.setdefault("env", environment())
    return subprocess.Popen(command(strata, prm, np, mpiexec, sets, args), **popen)


class Strata:
    """How a script runs Strata: the executable, the parameter file, the
    ranks, mpiexec and the --set options that every run gets first. The
    methods take the settings of one run and may change the prm or ranks."""

    def __init__(self, executable, prm=None, np=1, mpiexec="mpiexec", sets=()):
        self.executable = executable
        self.prm = prm
        self.np = np
        self.mpiexec = mpiexec
        self.sets = list(sets)

    @classmethod
    def from_args(cls, a, prm=None):
        """From the options of options.add_run_options (a.strata, a.prm,
        a.np, a.mpiexec, a.set; those a script does not have take their
        defaults); @p prm for a script without --prm."""
        return cls(a.strata, prm or getattr(a, "prm", None), getattr(a, "np", None) or 1,
                   getattr(a, "mpiexec", None) or "mpiexec", getattr(a, "set", None) or ())

    def _arguments(self, sets, prm, np):
        return (self.executable, prm or self.prm, np or self.np, self.mpiexec,
                self.sets + list(sets))

    def command(self, sets=(), prm=None, np=None, args=()):
        """The command line of one run (see command())."""
        return command(*self._arguments(sets, prm, np), args=args)

    def run(self, sets=(), prm=None, np=None, **kwargs):
        """Run to the end (see run(): args, check, timeout, cwd, prefix)."""
        return run(*self._arguments(sets, prm, np), **kwargs)

    def start(self, sets=(), prm=None, np=None, args=(), **popen):
        """Start a run (see start())."""
        return start(*self._arguments(sets, prm, np), args=args, **popen)

    def statistics(self, out, sets=(), prm=None, np=None, fields=None, table="statistics.csv",
                   **kwargs):
        """Run with 'Output directory' @p out (and, with fields=False, no
        field output) and return the rows of its @p table (see
        statistics.read)."""
        extra = list(sets) + ["Output directory=" + out]
        if fields is not None:
            extra.append("Output/Write fields=%s" % ("true" if fields else "false"))
        self.run(extra, prm, np, **kwargs)
        return statistics.read(out, table)
