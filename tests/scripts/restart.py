#!/usr/bin/env python3
"""Checkpoint and restart: a resumed run continues an interrupted one as if
nothing had happened.

Every mode first runs the prm uninterrupted (the reference, with the same
checkpoint settings), then interrupts a second run in the mode's way and
resumes it with --resume, and compares the resumed run's statistics.csv
(every row and every column but timings) and its last field and particle
output with the reference: exactly when the resume runs on the ranks the
checkpoint was written on, to --tolerance on another number of ranks.

  --mode stop     stop the run at 'Maximum number of steps' after a checkpoint
  --mode kill     SIGKILL the run once a checkpoint exists and more steps ran
  --mode corrupt  as stop, then truncate a file of the newest checkpoint: the
                  resume must name it and use the previous slot
  --mode signal   SIGTERM the run: it must write a checkpoint and exit with 5
  --mode errors   --resume without checkpoint, with a changed parameter (the
                  output directory byte for byte as before), with every
                  checkpoint damaged (each named with what is wrong)
  --mode interrupt  SIGINT (--signal) the ranks during a long step: the
                  acknowledgement within 1 s, a second signal ends the ranks
                  within 1 s with 128 + signal and no checkpoint (mpirun
                  returns within 10 s, a single rank's run within 2 s)
  --mode ownership  a new run next to another run's checkpoints is refused
                  (the folder unchanged); a resume from an older slot whose
                  newer slots are damaged keeps its own new checkpoint

  restart.py --strata build/strata --prm P --np 1 [--resume-np 2] --mode M
             --every N --stop-at S --set ...
"""

import glob
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, folders, options, run as runner, statistics, vtu  # noqa: E402

TIMING = ("_seconds", "peak_memory_MB")
# Whether the Stokes matrix was kept from the step before: a resumed run
# assembles its first step in full (the same solution, to the last digit).
COST = ("matrix_reused",)
# Solver-dependent on another number of ranks (the preconditioner depends on
# the partition): compared only when the resume runs on the same ranks.
SOLVER = ("outer_iterations", "inner_iterations", "cg_fallbacks", "nonlinear_iterations", "nonlinear_history",
          "nonlinear_change", "nonlinear_residual", "nonlinear_change_history", "nonlinear_criterion",
          "newton_iterations", "line_search_steps",
          "residual", "temperature_iterations", "cells_inexact_weights")
# Particle census columns: integers, exact on any number of ranks.
CENSUS = ("step", "particles", "particles_min_per_cell", "particles_max_per_cell",
          "particles_added", "particles_split", "particles_removed", "particles_lost",
          "cells_mixed_materials", "particles_in_mixed_cells", "converged")


def compare_tables(reference, resumed, exact, tolerance, name, close=()):
    """Failures of the resumed table against the reference: every column
    exactly, or (not exact) the census exactly and the columns matching
    @p close to the tolerance, relative to the column's largest value."""
    failures = []
    if len(reference) != len(resumed):
        return ["%s: %d rows, the reference has %d" % (name, len(resumed), len(reference))]
    steps = [r.get("step") for r in resumed]
    if len(set(steps)) != len(steps):
        failures.append("%s: duplicate steps" % name)
    worst = {}
    scale = {}
    for a in reference:
        for column, x in a.items():
            try:
                scale[column] = max(scale.get(column, 0.0), abs(float(x)))
            except (TypeError, ValueError):
                pass
    for i, (a, b) in enumerate(zip(reference, resumed)):
        for column in a:
            if column.endswith(TIMING) or column in COST:
                continue
            if not exact and (column in SOLVER or not (
                    column in CENSUS or any(column.endswith(c) for c in close))):
                continue
            x, y = a[column], b.get(column)
            if exact or column in CENSUS:
                if x != y:
                    failures.append("%s row %d %s: %s, reference %s" % (name, i, column, y, x))
                continue
            try:
                fx, fy = float(x), float(y)
            except (TypeError, ValueError):
                if x != y:
                    failures.append("%s row %d %s: %s, reference %s" % (name, i, column, y, x))
                continue
            # Relative to the column's largest value (some pass through 0).
            d = abs(fx - fy) / max(scale.get(column, 0.0), 1e-300)
            worst[column] = max(worst.get(column, 0.0), d)
    for column, d in sorted(worst.items()):
        if d > tolerance:
            failures.append("%s %s: relative difference %.3e > %.0e" % (name, column, d, tolerance))
    if not failures:
        print("ok   %s: %d rows agree %s" % (name, len(reference),
              "exactly" if exact else "(largest difference %.2e)" % max(worst.values() or [0])))
    return failures[:20]


def last_output(directory, kind):
    """Points and data of the last PVTU of a kind, rows sorted."""
    import numpy
    from vtk.util.numpy_support import vtk_to_numpy
    files = sorted(glob.glob(os.path.join(directory, "fields", kind + "_*.pvtu")))
    if not files:
        return None, None
    grid = vtu.read_grid(files[-1])
    columns = [vtk_to_numpy(grid.GetPoints().GetData()).reshape(grid.GetNumberOfPoints(), -1)]
    data = grid.GetPointData()
    for k in range(data.GetNumberOfArrays()):
        if data.GetArrayName(k) in ("id",):
            continue
        a = vtk_to_numpy(data.GetArray(k))
        columns.append(a.reshape(grid.GetNumberOfPoints(), -1))
    table = numpy.hstack(columns).astype(float)
    order = numpy.lexsort(table.T[::-1])
    return os.path.basename(files[-1]), table[order]


def compare_output(reference, resumed, exact, tolerance):
    import numpy
    failures = []
    with open(os.path.join(reference, "solution.pvd")) as f:
        a = f.read()
    with open(os.path.join(resumed, "solution.pvd")) as f:
        b = f.read()
    if exact and a != b:
        failures.append("solution.pvd differs from the reference")
    if not exact:
        # The same files, at times that agree to the tolerance.
        import re
        pattern = re.compile(r'timestep="([^"]*)"(.*?)file="([^"]*)"')
        ta, tb = pattern.findall(a), pattern.findall(b)
        if [(x[1], x[2]) for x in ta] != [(x[1], x[2]) for x in tb]:
            failures.append("solution.pvd lists other files than the reference")
        elif any(abs(float(x[0]) - float(y[0])) > tolerance * max(abs(float(x[0])), 1e-300)
                 for x, y in zip(ta, tb)):
            failures.append("solution.pvd times differ from the reference's by more than %g"
                            % tolerance)
    for kind in ("solution", "particles"):
        name_a, ta = last_output(reference, kind)
        name_b, tb = last_output(resumed, kind)
        if name_a is None:
            continue
        if name_a != name_b or ta.shape != tb.shape:
            failures.append("%s: last output %s %s, reference %s %s"
                            % (kind, name_b, None if tb is None else tb.shape, name_a, ta.shape))
            continue
        d = numpy.abs(ta - tb).max() / max(numpy.abs(ta).max(), 1e-300)
        ok = d == 0 if exact else d <= tolerance
        print("%s %s %s: largest difference %.3e" % ("ok  " if ok else "FAIL", kind, name_a, d))
        if not ok:
            failures.append("%s output differs by %.3e" % (kind, d))
    return failures


def start(a, np, sets, resume=False):
    return runner.start(a.strata, a.prm, np, a.mpiexec, sets, args=["--resume"] if resume else [],
                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                        start_new_session=True)


def run(a, np, sets, resume=False, expect=0):
    t0 = time.time()
    p = start(a, np, sets, resume)
    out, _ = p.communicate()
    print("  %s%s on %d rank(s): exit %d, %.1f s" % ("resume" if resume else "run",
          "", np, p.returncode, time.time() - t0))
    if p.returncode != expect:
        print(out[-3000:])
        raise RuntimeError("exit status %d, expected %d" % (p.returncode, expect))
    return out


def n_rows(directory):
    try:
        with open(os.path.join(directory, "statistics.csv")) as f:
            return max(0, len(f.read().splitlines()) - 1)
    except OSError:
        return 0


def slots(directory):
    return sorted(glob.glob(os.path.join(directory, "checkpoints", "step-*")))


def wait_for(p, condition, what, limit=300):
    t0 = time.time()
    while not condition():
        if p.poll() is not None:
            raise RuntimeError("the run ended (exit %d) before %s:\n%s"
                               % (p.returncode, what, p.stdout.read()[-3000:]))
        if time.time() - t0 > limit:
            raise RuntimeError("timeout waiting for " + what)
        time.sleep(0.05)


def kill_group(p, sig):
    try:
        os.killpg(p.pid, sig)
    except ProcessLookupError:
        pass


def main():
    ap = options.parser(__doc__)  # --np: the ranks of the interrupted run
    ap.add_argument("--resume-np", type=int, default=0, help="ranks of the resume (default --np)")
    ap.add_argument("--mode", required=True,
                    choices=("stop", "kill", "corrupt", "signal", "errors", "interrupt",
                             "ownership"))
    ap.add_argument("--signal", default="SIGINT", help="interrupt: the signal sent twice")
    ap.add_argument("--delay", type=float, default=1.0,
                    help="interrupt: seconds after the progress line of step 0")
    ap.add_argument("--every", type=int, default=5, help="steps between checkpoints")
    ap.add_argument("--stop-at", type=int, default=12, help="where the interrupted run stops")
    ap.add_argument("--tolerance", type=float, default=1e-6)
    ap.add_argument("--close", nargs="*", default=[],
                    help="on another number of ranks: the columns (or their endings) compared "
                         "to --tolerance; quantities that are round-off, such as a shear "
                         "stress that is 0, are left out")
    ap.add_argument("--round-off", action="store_true",
                    help="compare as across rank counts even on the same ranks: an adapted "
                         "mesh numbers its cells in the order of its history, the mesh loaded "
                         "from a checkpoint in the order of its tree, so the sums over cells "
                         "run in another order (doc/adaptivity.md)")
    ap.add_argument("--keep", help="keep the run folders here")
    a = ap.parse_args()
    resume_np = a.resume_np or a.np
    exact = resume_np == a.np and not a.round_off
    tmp = a.keep or tempfile.mkdtemp()
    if a.keep and os.path.exists(tmp):
        shutil.rmtree(tmp)
    os.makedirs(tmp, exist_ok=True)
    reference = os.path.join(tmp, "reference")
    resumed = os.path.join(tmp, "resumed")
    common = a.set + ["Checkpoints/Steps between checkpoints=%d" % a.every]
    failures = []
    try:
        if a.mode == "errors":
            return errors(a, common, resumed)
        if a.mode == "interrupt":
            return interrupt(a, common, resumed)
        if a.mode == "ownership":
            return ownership(a, common, resumed)
        run(a, a.np if exact else resume_np, common + ["Output directory=" + reference])

        sets = common + ["Output directory=" + resumed]
        if a.mode in ("stop", "corrupt"):
            run(a, a.np, sets + ["Time/Maximum number of steps=%d" % a.stop_at])
        elif a.mode == "kill":
            p = start(a, a.np, sets)
            wait_for(p, lambda: slots(resumed) and n_rows(resumed) >= a.every + 3,
                     "a checkpoint and 3 more steps")
            kill_group(p, signal.SIGKILL)
            p.wait()
            print("  killed with SIGKILL at %d statistics rows, checkpoints %s"
                  % (n_rows(resumed), [os.path.basename(s) for s in slots(resumed)]))
        elif a.mode == "signal":
            p = start(a, a.np, sets + ["Checkpoints/Steps between checkpoints=0"])
            wait_for(p, lambda: n_rows(resumed) >= a.stop_at, "%d steps" % a.stop_at)
            # Signal the ranks themselves (a batch system signals every task;
            # mpirun forwards SIGUSR1 only).
            if a.np == 1:
                kill_group(p, signal.SIGTERM)
            else:
                kill_group(p, signal.SIGUSR1)
            out, _ = p.communicate()
            print("  signalled at %d rows: exit %d" % (a.stop_at, p.returncode))
            if p.returncode != 5:
                failures.append("exit status %d after the signal, expected 5" % p.returncode)
            # Either the signal came between steps (a checkpoint after the
            # step), or during the next step's solve, which is abandoned
            # with a checkpoint of the state before it: both resume alike.
            if not ("with a checkpoint; continue with --resume" in out or
                    "with a checkpoint of the state before it" in out):
                failures.append("no stop message:\n" + out[-2000:])
            if not slots(resumed):
                failures.append("no checkpoint after the signal")
        before = [os.path.basename(x) for x in slots(resumed)]
        if a.mode == "corrupt":
            s = slots(resumed)
            if len(s) < 2:
                raise RuntimeError("need two checkpoints, have %s" % s)
            victim = os.path.join(s[-1], "mesh_fixed.data")
            size = os.path.getsize(victim)
            with open(victim, "r+b") as f:
                f.truncate(size // 2)
            print("  truncated %s to %d bytes" % (victim, size // 2))

        out = run(a, resume_np, sets, resume=True)
        if a.mode == "corrupt":
            name = before[-1]
            if "skipping the checkpoint" not in out or name not in out or \
                    "mesh_fixed.data" not in out:
                failures.append("no message naming the damaged checkpoint:\n" + out[-2000:])
            older = before[-2]
            if "Resumed from" not in out or older not in out.split("Resumed from")[1].split("\n")[0]:
                failures.append("did not resume from the previous slot " + older)
            else:
                print("ok   resumed from the previous slot " + older)
        for line in out.splitlines():
            if "Resumed from" in line or "skipping" in line:
                print("  " + line)

        failures += compare_tables(statistics.read(reference, raw=True),
                                   statistics.read(resumed, raw=True), exact,
                                   a.tolerance, "statistics.csv", a.close)
        if os.path.exists(os.path.join(reference, "tracers.csv")):
            failures += compare_tables(statistics.read(reference, "tracers.csv", raw=True),
                                       statistics.read(resumed, "tracers.csv", raw=True), exact,
                                       a.tolerance, "tracers.csv", a.close)
        if os.path.exists(os.path.join(reference, "solution.pvd")):
            failures += compare_output(reference, resumed, exact, a.tolerance)
    finally:
        if not a.keep:
            shutil.rmtree(tmp, ignore_errors=True)
    return checks.report(failures)


def errors(a, common, folder):
    """Clear InputErrors (exit 2, one message from rank 0) for bad resumes;
    a rejected resume writes nothing."""
    failures = []

    def check(sets, expect, what, unchanged=False):
        before = folders.checksums(folder)
        p = start(a, a.np, sets, resume=True)
        out, _ = p.communicate()
        ok = p.returncode == 2 and all(e in out for e in expect) and \
            out.count("strata: error") == 1
        changed = folders.changed(before, folders.checksums(folder)) if unchanged else []
        print("%s %s: exit %d: %s" % ("ok  " if ok and not changed else "FAIL", what,
                                      p.returncode,
                                      out.strip().splitlines()[-1] if out.strip() else ""))
        if not ok:
            failures.append(what + ":\n" + out[-2000:])
        if changed:
            failures.append(what + ": the rejected resume changed " + ", ".join(changed))
        return out

    sets = common + ["Output directory=" + folder]
    check(sets, ["there is no checkpoint in"], "no checkpoint")
    run(a, a.np, sets + ["Time/Maximum number of steps=%d" % (2 * a.every)])
    check(sets + ["Particles/Particles per cell=25"],
          ["Particles/Particles per cell", "cannot continue this run"], "changed parameter",
          unchanged=True)
    check(sets + ["Time/Fixed time step=0.002"], ["Time/Fixed time step"], "changed time step",
          unchanged=True)
    # Every slot damaged, each in its own way: each is named with its reason.
    s = slots(folder)
    if len(s) < 2:
        failures.append("need two checkpoints, have %s" % s)
    else:
        victim = os.path.join(s[-1], "mesh_fixed.data")
        size = os.path.getsize(victim)
        with open(victim, "r+b") as f:
            f.truncate(size // 2)
        os.remove(os.path.join(s[-2], "MANIFEST"))
        reasons = [os.path.basename(s[-1]), "mesh_fixed.data has %d bytes" % (size // 2),
                   os.path.basename(s[-2]), "has no MANIFEST"]
        out = check(sets, ["none of the 2 checkpoint(s)"] + reasons, "every checkpoint damaged",
                    unchanged=True)
        if "see the warnings above" in out:
            failures.append("every checkpoint damaged: refers to warnings")
    return checks.report(failures)


def rank_pids(p, np):
    """The processes of the ranks: the run itself, or mpirun's children
    (Open MPI puts each rank in a process group of its own)."""
    if np == 1:
        return [p.pid]
    t0 = time.time()
    while time.time() - t0 < 60:
        children = []
        for entry in os.listdir("/proc"):
            if not entry.isdigit():
                continue
            try:
                with open("/proc/%s/stat" % entry) as f:
                    fields = f.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == p.pid:
                children.append(int(entry))
        if len(children) >= np:
            return children
        time.sleep(0.1)
    raise RuntimeError("cannot find the %d ranks under mpirun %d" % (np, p.pid))


def alive(pid):
    """Whether a process still runs: a zombie (ended, not yet reaped by
    mpirun) counts as ended."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def interrupt(a, common, folder):
    """The first signal is acknowledged at once; a second one stops the run
    at once, without a checkpoint, with exit status 128 + signal."""
    sig = getattr(signal, a.signal)
    failures = []
    sets = common + ["Output directory=" + folder, "Checkpoints/Steps between checkpoints=0"]
    p = start(a, a.np, sets)
    lines = []

    def read():
        for line in p.stdout:
            lines.append((time.time(), line))
    reader = threading.Thread(target=read, daemon=True)
    reader.start()

    def wait_line(text, since, limit):
        while time.time() - since < limit:
            for t, line in list(lines):
                if t >= since - 1 and text in line:
                    return t
            if p.poll() is not None:
                break
            time.sleep(0.01)
        return None

    # In the solve of step 1: its progress line comes after the solve, and
    # the rest of step 0 (time step, particle motion) is short.
    if wait_line("step    0", time.time(), 600) is None:
        kill_group(p, signal.SIGKILL)
        raise RuntimeError("no step 0:\n" + "".join(l for _, l in lines)[-3000:])
    pids = rank_pids(p, a.np)
    time.sleep(a.delay)
    t1 = time.time()
    for pid in pids:
        os.kill(pid, sig)
    t_ack = wait_line("received: finishing step ", t1, 5)
    if t_ack is None:
        failures.append("no acknowledgement within 5 s")
    else:
        print("  acknowledged %.3f s after the first %s" % (t_ack - t1, a.signal))
        if t_ack - t1 > 1:
            failures.append("acknowledged only after %.2f s" % (t_ack - t1))
        ack = [l for t, l in lines if "received: finishing step " in l][0]
        print("  " + ack.strip())
        # The step computed then: the one after the last progress line (in
        # its solve), or that one (in its particle motion).
        done = [int(l.split()[1]) for t, l in lines
                if t <= t_ack and l.startswith("step ") and l.split()[1].isdigit()]
        named = int(ack.split("finishing step ")[1].split(",")[0])
        if not done or named not in (done[-1], done[-1] + 1):
            failures.append("the acknowledgement names step %d, the last progress line "
                            "was step %s" % (named, done[-1] if done else None))
    if p.poll() is not None:
        failures.append("the run ended (exit %d) before the second signal; make the step "
                        "longer" % p.returncode)
    t2 = time.time()
    for pid in pids:
        try:
            os.kill(pid, sig)
        except ProcessLookupError:
            pass
    # What Strata controls is how soon its ranks end; with several ranks
    # mpirun's own teardown after ranks that ended non-zero comes on top
    # (measured 2.07 s with Open MPI 4.1 on 2 ranks) and is bounded apart.
    t_ranks = None
    while time.time() - t2 < 30:
        if not any(alive(pid) for pid in pids):
            t_ranks = time.time()
            break
        time.sleep(0.005)
    try:
        p.wait(timeout=30)
    except subprocess.TimeoutExpired:
        kill_group(p, signal.SIGKILL)
        p.wait()
    t_end = time.time()
    if t_ranks is None:
        t_ranks = t_end
    reader.join(timeout=5)
    out = "".join(l for _, l in lines)
    print("  the ranks ended %.3f s after the second %s; the run returned after %.3f s "
          "with exit status %d" % (t_ranks - t2, a.signal, t_end - t2, p.returncode))
    if t_ranks - t2 > 1:
        failures.append("the ranks ended %.2f s after the second signal, more than 1 s"
                        % (t_ranks - t2))
    launcher = 2 if a.np == 1 else 10
    if t_end - t2 > launcher:
        failures.append("the run returned %.2f s after the second signal, more than %d s"
                        % (t_end - t2, launcher))
    if p.returncode != 128 + sig:
        failures.append("exit status %d, expected %d" % (p.returncode, 128 + sig))
    if "without a checkpoint" not in out:
        failures.append("no message for the second signal")
    if slots(folder):
        failures.append("a checkpoint was written: %s" % slots(folder))
    if failures:
        print(out[-3000:])
    return checks.report(failures)


def ownership(a, common, folder):
    """Checkpoints belong to one run: a new run (with other or the same
    parameters, no --resume) next to them is refused and changes nothing;
    a resume from an older slot, the newer ones damaged, with fewer slots
    kept, keeps its own new checkpoint and the old valid one."""
    failures = []
    sets = common + ["Output directory=" + folder]
    run(a, a.np, sets + ["Time/Maximum number of steps=%d" % (3 * a.every),
                         "Checkpoints/Number of checkpoints kept=3"])
    for what, extra in (("other parameters", ["Particles/Particles per cell=25"]),
                        ("the same parameters", [])):
        before = folders.checksums(folder)
        p = start(a, a.np, sets + extra)
        out, _ = p.communicate()
        changed = folders.changed(before, folders.checksums(folder))
        ok = p.returncode == 2 and out.count("strata: error") == 1 and \
            os.path.join(folder, "checkpoints") in out and "--resume" in out and not changed
        print("%s a new run with %s next to another run's checkpoints: exit %d: %s"
              % ("ok  " if ok else "FAIL", what, p.returncode,
                 out.strip().splitlines()[-1][:300] if out.strip() else ""))
        if not ok:
            failures.append("new run with %s: exit %d, changed %s:\n%s"
                            % (what, p.returncode, changed, out[-2000:]))
    # Damage the two newest of the three slots; resume keeping 2, with a
    # checkpoint after 2 steps.
    s = slots(folder)
    names = [os.path.basename(x) for x in s]
    for victim in s[1:]:
        os.remove(os.path.join(victim, "MANIFEST"))
    first = int(names[0].split("-")[1])
    mine = "step-%06d" % (first + 2)
    out = run(a, a.np, sets + ["Checkpoints/Number of checkpoints kept=2",
                               "Checkpoints/Steps between checkpoints=2",
                               "Time/Maximum number of steps=%d" % (first + 2)], resume=True)
    after = [os.path.basename(x) for x in slots(folder)]
    ok = after == [names[0], mine]
    print("%s resumed from %s (newer %s damaged), kept 2, checkpoint at %s: slots now %s"
          % ("ok  " if ok else "FAIL", names[0], names[1:], mine, after))
    if not ok:
        failures.append("slots after the resume %s, expected %s" % (after, [names[0], mine]))
    return checks.report(failures)


if __name__ == "__main__":
    sys.exit(main())
