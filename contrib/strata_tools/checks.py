"""The checks of a test script: each printed as it is made, counted, and
the exit status.

    c = checks.Checks()
    c.check(vrms < 1e-11, "vrms %.3e" % vrms)   # prints 'ok   ...' or 'FAIL ...'
    c.fail("exit status 3, expected 2")        # printed as 'FAIL: ...' by finish()
    return c.finish()                          # prints '1 failure(s)'; returns 1

or, for a list of failure messages, return checks.report(failures).
"""


def report(failures, count=True, suffix=""):
    """Print each of @p failures as 'FAIL: MESSAGE' and, with @p count,
    'N failure(s)' and @p suffix; return the exit status: 1 if there is a
    failure, else 0."""
    for m in failures:
        print("FAIL: " + m)
    if count:
        print("%d failure(s)%s" % (len(failures), suffix))
    return 1 if failures else 0


def stop_problems(p, status, expected=(), noise=(), tag="strata: error:", what="message"):
    """What is wrong with how the run @p p (a CompletedProcess) ended, as a
    list: an exit status other than @p status, a @p tag line ('strata:
    error:') in stderr other than once (one message, from rank 0), stderr
    without one of the @p expected substrings, or @p noise (backtraces, MPI
    abort text) anywhere in the output."""
    problems = []
    if p.returncode != status:
        problems.append("exit status %d, expected %d" % (p.returncode, status))
    for e in expected:
        if e not in p.stderr:
            problems.append("%s lacks %r" % (what, e))
    if p.stderr.count(tag) != 1:
        problems.append("the %s appears %d times, expected once" % (what, p.stderr.count(tag)))
    for n in noise:
        if n in p.stdout + p.stderr:
            problems.append("output has %r" % n)
    return problems


class Checks:
    """The failures of a test so far (.failures, a list of messages)."""

    def __init__(self):
        self.failures = []
        self._unprinted = []

    def check(self, ok, message):
        """Print 'ok   MESSAGE' or 'FAIL MESSAGE', count a failure; return
        @p ok."""
        print(("ok   " if ok else "FAIL ") + message, flush=True)
        if not ok:
            self.failures.append(message)
        return ok

    def fail(self, message):
        """Count a failure; finish() prints it as 'FAIL: MESSAGE'."""
        self.failures.append(message)
        self._unprinted.append(message)

    def extend(self, messages):
        """fail() each of @p messages."""
        for m in messages:
            self.fail(m)

    def finish(self, count=True, suffix=""):
        """Print the failures of fail() ('FAIL: ...') and, with @p count,
        'N failure(s)' and @p suffix; return the exit status: 1 if anything
        failed, else 0."""
        report(self._unprinted, count=False)
        self._unprinted = []
        if count:
            print("%d failure(s)%s" % (len(self.failures), suffix))
        return 1 if self.failures else 0
