#!/usr/bin/env python3
"""Bad input gets one clear message from rank 0: exit status 2, the file and
line or parameter named, the expected form or nearest valid name, no
backtrace and no MPI abort noise, on 1 and on 2 MPI ranks."""

import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run  # noqa: E402

# Stands for the prm text of a case whose parameter file is a directory
# (scenes/, holding one.prm).
DIRECTORY = object()
LONG_NAME = "a" * (10 * 1024 * 1024)
# Materials with a layout, so that the constants reach muparser.
LAYOUT = "subsection Materials\n  set Names = a, b\n  set Layout = b: y > 0.5\n"

# (name, prm text or None for no file, extra arguments, expected substrings)
CASES = [
    ("misspelt parameter",
     "subsection Geometry\n  set Global refinment = 3\nend\n", [],
     ["bad.prm:2:", "unknown parameter 'Global refinment'", "did you mean 'Global refinement'"]),
    ("parameter in the wrong subsection",
     "set Global refinement = 3\n", [], ["bad.prm:1:", "is a parameter of subsection 'Geometry'"]),
    ("misspelt subsection",
     "subsection Geometri\nend\n", [], ["bad.prm:1:", "did you mean 'Geometry'"]),
    ("value not in a selection",
     "subsection Discretization\n  set Stokes element = Q2-P1\nend\n", [],
     ["bad.prm:2:", "invalid value 'Q2-P1'", "did you mean 'Q2-P1disc'"]),
    ("unparsable number",
     "subsection Geometry\n  set Global refinement = four\nend\n", [],
     ["bad.prm:2:", "invalid value 'four'", "Integer"]),
    ("bad number in a material list",
     "subsection Materials\n  set Names = a, b\n  set Bulk viscosity = 1, x\nend\n", [],
     ["bad.prm:3:", "'Materials/Bulk viscosity'", "'x' is not a finite number"]),
    ("theta with BDF2",
     "subsection Temperature\n  set Model temperature = true\n  set Theta = 1\nend\n", [],
     ["bad.prm:3:", "'Temperature/Theta'", "is BDF2", "Time discretization = theta"]),
    ("entropy-viscosity parameter without entropy viscosity",
     "subsection Temperature\n  set Model temperature = true\n"
     "  set Entropy viscosity cR = 0.2\nend\n", [],
     ["bad.prm:3:", "'Temperature/Entropy viscosity cR'", "is not 'entropy viscosity'"]),
    ("coupling iterations without a temperature",
     "subsection Temperature\n  set Coupling iterations = 5\nend\n", [],
     ["bad.prm:2:", "'Temperature/Coupling iterations'", "'Temperature/Model temperature' is false"]),
    ("unknown material in a list",
     "subsection Materials\n  set Names = fluid, block\n  set Viscosity = fluid: 1, blok: 2\nend\n", [],
     ["bad.prm:3:", "unknown material 'blok'", "did you mean 'block'"]),
    ("non-positive viscosity",
     "subsection Materials\n  set Viscosity = -1\nend\n", [], ["bad.prm:2:", "must be positive"]),
    ("missing end",
     "subsection Geometry\n  set Global refinement = 3\n", [], ["bad.prm:1:", "not closed with 'end'"]),
    ("line that is not a statement",
     "Dimension = 2\n", [], ["bad.prm:1:", "cannot parse", "expected 'set NAME = VALUE'"]),
    ("parameter set twice",
     "set Dimension = 2\nset Dimension = 2\n", [], ["bad.prm:2:", "already set on line 1"]),
    ("missing file", None, [], ["cannot open the parameter file", "no such file"]),
    ("vector with the wrong dimension",
     "set Dimension = 3\nsubsection Geometry\n  set Box extent = 1, 2\nend\n", [],
     ["bad.prm:3:", "has 2 entries, but 'Dimension = 3' needs 3"]),
    ("benchmark with its own materials overridden",
     "subsection Benchmark\n  set Name = SolCx\nend\nsubsection Materials\n  set Viscosity = 3\nend\n", [],
     ["bad.prm:5:", "is defined by 'Benchmark/Name = SolCx'"]),
    ("2D benchmark in 3D",
     "set Dimension = 3\nsubsection Benchmark\n  set Name = SolCx\nend\n", [],
     ["bad.prm:3:", "is a 2D benchmark"]),
    ("velocity with the wrong number of components",
     "subsection Boundary conditions\n  set Top = velocity\n  set Top velocity = 1\nend\n", [],
     ["bad.prm:3:", "needs 2 expressions"]),
    ("velocity expression without a velocity condition",
     "subsection Boundary conditions\n  set Top velocity = 1; 0\nend\n", [],
     ["bad.prm:2:", "prescribes no velocity"]),
    ("Front face in 2D",
     "subsection Boundary conditions\n  set Front = no slip\nend\n", [],
     ["bad.prm:2:", "no Front face in 2D"]),
    ("expression that does not parse",
     "subsection Materials\n  set Names = a, b\n  set Layout = b: x <* 0.5\nend\n", [],
     ["bad.prm:3:", "'Materials/Layout'", "cannot evaluate"]),
    ("Courant number above 1 with particles",
     "subsection Particles\n  set Particles per cell = 16\nend\n"
     "subsection Time\n  set Courant number = 3\nend\n", [],
     ["bad.prm:5:", "'Time/Courant number'", "at most 1 is allowed"]),
    ("viscosity expression with an unknown variable",
     "subsection Materials\n  set Viscosity = exp(2 * q * y)\nend\n", [],
     ["bad.prm:2:", "'Materials/Viscosity'", "material 'fluid'", "x, y, t, T, p, edot"]),
    ("density expression of z in 2D",
     "subsection Materials\n  set Names = a, b\n  set Density = a: 1, b: 1 + z\nend\n", [],
     ["bad.prm:3:", "'Materials/Density'", "material 'b'", "x, y, t, T, p, edot"]),
    ("viscosity expression of T without a temperature",
     "subsection Materials\n  set Viscosity = exp(-T)\nend\n", [],
     ["bad.prm:2:", "'Materials/Viscosity'", "temperature T", "Model temperature"]),
    ("expressions with too many entries",
     "subsection Materials\n  set Names = a, b\n  set Viscosity = 1, min(x, 2), 3\nend\n", [],
     ["bad.prm:3:", "'Materials/Viscosity'", "3 values for 2 materials"]),
    ("exact solution with a built-in benchmark",
     "subsection Benchmark\n  set Name = SolCx\n  set Exact solution = 0; 0; 0\nend\n", [],
     ["bad.prm:3:", "'Benchmark/Exact solution'", "has its own exact solution"]),
    ("exact solution with too few components",
     "subsection Benchmark\n  set Exact solution = 0; y\nend\n", [],
     ["bad.prm:2:", "'Benchmark/Exact solution'"]),
    ("materials from the scene without a benchmark",
     "subsection Benchmark\n  set Materials from = scene\nend\n", [],
     ["bad.prm:2:", "'Benchmark/Materials from'", "name the benchmark"]),
    ("both nonlinear tests off",
     "subsection Nonlinear solver\n  set Tolerance = 0\n  set Residual tolerance = 0\nend\n", [],
     ["bad.prm:3:", "'Nonlinear solver/Residual tolerance'", "at least one"]),
    ("refinement region without levels",
     "subsection Geometry\n  set Refinement regions = abs(y - 0.5) < 0.1\nend\n", [],
     ["bad.prm:2:", "'Geometry/Refinement regions'", "'levels: condition'"]),
    ("refinement region that does not parse",
     "subsection Geometry\n  set Refinement regions = 2: abs(y - ) < 0.1\nend\n", [],
     ["bad.prm:2:", "'Geometry/Refinement regions'", "cannot evaluate"]),
    ("layout naming an unknown material",
     "subsection Materials\n  set Names = a, b\n  set Layout = c: x < 0.5\nend\n", [],
     ["bad.prm:3:", "unknown material 'c'"]),
    ("timed change of a misspelt material parameter",
     "subsection Timed changes\n  set Changes = 0.5: Materials/Densty = 2\nend\n", [],
     ["bad.prm:2:", "'Materials/Densty'", "did you mean 'Density'"]),
    ("timed change outside subsection Materials",
     "subsection Timed changes\n  set Changes = 0.5: Gravity/Magnitude = 2\nend\n", [],
     ["bad.prm:2:", "only entries of subsection Materials"]),
    ("timed change of a fixed parameter",
     "subsection Timed changes\n  set Changes = 1: Materials/Names = a\nend\n", [],
     ["bad.prm:2:", "fixed for the run"]),
    ("temperature face that does not exist",
     "subsection Temperature\n  set Model temperature = true\n  set Fixed temperature = botom: 1\nend\n",
     [], ["bad.prm:3:", "did you mean 'bottom'"]),
    ("temperature-dependent viscosity without temperature",
     "subsection Materials\n  set Temperature factor = 1\nend\n", [],
     ["bad.prm:2:", "set 'Temperature/Model temperature = true'"]),
    ("creep law with an activation energy without temperature",
     "subsection Materials\n  set Rheology = dislocation\n  set Dislocation prefactor = 1e-16\n"
     "  set Dislocation activation energy = 5e5\nend\n", [],
     ["bad.prm:4:", "'Materials/Dislocation activation energy'", "set 'Temperature/Model temperature = true'"]),
    ("diffusion creep without a prefactor",
     "subsection Materials\n  set Rheology = diffusion\nend\n", [],
     ["'Materials/Diffusion prefactor'", "positive value for the diffusion creep material 'fluid'"]),
    ("grain-size dependent diffusion creep without a grain size",
     "subsection Materials\n  set Rheology = diffusion\n  set Diffusion prefactor = 1e-18\n"
     "  set Diffusion grain size exponent = 3\nend\n", [],
     ["'Materials/Grain size'", "grain-size dependent diffusion creep material 'fluid'"]),
    ("dislocation stress exponent below 1",
     "subsection Materials\n  set Rheology = dislocation\n  set Dislocation prefactor = 1\n"
     "  set Dislocation stress exponent = 0.5\nend\n", [],
     ["bad.prm:4:", "'Materials/Dislocation stress exponent'", "at least 1"]),
    ("negative viscosity bound of one material",
     "subsection Materials\n  set Names = a, b\n  set Minimum viscosity = b: -1\nend\n", [],
     ["bad.prm:3:", "'Materials/Minimum viscosity'", "material 'b'"]),
    ("minimum viscosity above the maximum",
     "subsection Materials\n  set Minimum viscosity = 10\n  set Maximum viscosity = 1\nend\n", [],
     ["bad.prm:3:", "'Materials/Maximum viscosity'", "must exceed 'Minimum viscosity'"]),
    ("a law without a creep mechanism",
     "subsection Materials\n  set Rheology = elastic\n  set Shear modulus = 1\nend\n", [],
     ["bad.prm:2:", "'Materials/Rheology'", "needs a creep mechanism"]),
    ("misspelt creep mechanism",
     "subsection Materials\n  set Rheology = dislocaton\nend\n", [],
     ["bad.prm:2:", "did you mean 'dislocation'"]),
    ("Newton with viscosity averaging",
     "subsection Materials\n  set Viscosity averaging = harmonic\nend\n"
     "subsection Nonlinear solver\n  set Scheme = newton\nend\n", [],
     ["bad.prm:5:", "'Nonlinear solver/Scheme'", "averaging to none"]),
    ("Newton with the coefficient reconstruction",
     "subsection Particles\n  set Particles per cell = 16\n"
     "  set Coefficient reconstruction = quadratic\nend\n"
     "subsection Nonlinear solver\n  set Scheme = newton\nend\n", [],
     ["bad.prm:6:", "'Nonlinear solver/Scheme'", "reconstruction to none"]),
    ("coefficient reconstruction with Gauss-point weights",
     "subsection Particles\n  set Particles per cell = 16\n  set Weights = gauss\n"
     "  set Coefficient reconstruction = quadratic\nend\n", [],
     ["bad.prm:4:", "'Particles/Coefficient reconstruction'", "integrates at Gauss points"]),
    ("too few particles for the coefficient reconstruction",
     "subsection Particles\n  set Particles per cell = 9\n  set Weights = bilinear\n"
     "  set Initial layout = random\n  set Coefficient reconstruction = quadratic\nend\n",
     ["--set", "Dimension=3"],
     ["'Particles/Particles per cell'", "coefficient reconstruction need at least 12"]),
    ("tracer point with the wrong dimension",
     "subsection Postprocess\n  set Tracer names = a\n  set Tracer points = 0.5\nend\n", [],
     ["bad.prm:3:", "expected 2"]),
    ("error inside an included file",
     "include base.prm\n", [], ["base.prm:2:", "did you mean 'Global refinement'"]),
    ("unknown command-line option", "", ["--sett", "Geometry/Global refinement=3"],
     ["unknown option '--sett'", "did you mean '--set'"]),
    ("misspelt override", "", ["--set", "Geometry/Global refinemnt=3"],
     ["--set 'Geometry/Global refinemnt=3'", "did you mean 'Global refinement'"]),
    ("unwritable output directory",
     "set Output directory = /proc/strata-cannot-write-here\n", [],
     ["'Output directory'", "cannot create or write"]),
    # Issue 14: right answers or a clear stop.
    ("layout condition that is NaN",
     "subsection Materials\n  set Names = a, block\n  set Layout = block: 0/0\nend\n", [],
     ["bad.prm:3:", "'Materials/Layout'", "is NaN at (", "must be a number everywhere"]),
    ("layout regions separated by a comma",
     "subsection Materials\n  set Names = fluid, sphere\n"
     "  set Layout = sphere: (x-0.5)^2 + (y-0.5)^2 < 0.01, y > 0.85\nend\n", [],
     ["bad.prm:3:", "'Materials/Layout'", "keep only the condition after it",
      "use ';' to separate regions", "sphere: y > 0.85"]),
    ("layout regions of two materials separated by a comma",
     "subsection Materials\n  set Names = fluid, a, b\n  set Layout = a: x < 0.5, b: y > 0.5\nend\n",
     [], ["bad.prm:3:", "'Materials/Layout'", "use ';' to separate regions"]),
    ("refinement region that is NaN",
     "subsection Geometry\n  set Refinement regions = 2: sqrt(y - 2)\nend\n", [],
     ["bad.prm:2:", "'Geometry/Refinement regions'", "'2: sqrt(y - 2)' is NaN at ("]),
    ("directory as the parameter file", DIRECTORY, [],
     ["scenes' is a directory, not a parameter file", "one.prm"]),
    ("include of a directory",
     "include scenes\n", [], ["bad.prm:1:", "cannot include '", "scenes': it is a directory, not a parameter file"]),
    ("particle option without particles",
     "subsection Particles\n  set Weights = linear\nend\n", [],
     ["bad.prm:2:", "'Particles/Weights'", "'Particles/Particles per cell' is not set",
      "set 'Particles per cell'"]),
    ("particle options without particles",
     "subsection Particles\n  set Split stretch = 2\n"
     "  set Minimum particles per cell = 4\n  set Initial layout = random\nend\n", [],
     ["bad.prm:4:", "'Particles/Initial layout'", "'Particles/Minimum particles per cell'",
      "'Particles/Split stretch'", "remove them"]),
    ("constant named like a coordinate",
     LAYOUT + "  set Constants = x = 1\nend\n", [],
     ["bad.prm:4:", "'Materials/Constants'", "'x' is a reserved name", "T, pi, _pi", "sin"]),
    ("constant name starting with a digit",
     LAYOUT + "  set Constants = 1x = 0.5\nend\n", [],
     ["bad.prm:4:", "'Materials/Constants'", "'1x' is not a valid constant name"]),
    ("constant name with a minus",
     LAYOUT + "  set Constants = r = 1, a-b = 1\nend\n", [],
     ["bad.prm:4:", "'Materials/Constants'", "'a-b' is not a valid constant name"]),
    ("non-ASCII constant name",
     LAYOUT + "  set Constants = \u00e9paisseur = 0.1\nend\n", [],
     ["bad.prm:4:", "'Materials/Constants'", "is not a valid constant name", "(ASCII)"]),
    ("10 MB constant name",
     LAYOUT + "  set Constants = " + LONG_NAME + " = 1\nend\n", [],
     ["bad.prm:4:", "'Materials/Constants'", "is longer than 64 characters",
      "(10485760 characters)"]),
    ("reserved constant name pi",
     "subsection Temperature\n  set Constants = pi = 3\nend\n", [],
     ["bad.prm:2:", "'Temperature/Constants'", "'pi' is a reserved name"]),
    ("expression for a per-material number",
     "subsection Materials\n  set Bulk viscosity = exp(-6.9*y)\nend\n", [],
     ["bad.prm:2:", "'Materials/Bulk viscosity'", "is not a finite number",
      "takes numbers, not expressions", "'Materials/Layout'",
      "'Materials/Viscosity' take expressions"]),
    ("subsection name of another code",
     "subsection Material model\nend\n", [],
     ["bad.prm:1:", "unknown subsection 'Material model'", "Strata's subsection for this is 'Materials'"]),
    ("keyword in upper case",
     "SET Dimension = 2\n", [], ["bad.prm:1:", "keywords are lower case", "did you mean 'set'?"]),
    ("keyword capitalised",
     "Subsection Geometry\nend\n", [], ["bad.prm:1:", "did you mean 'subsection'?"]),
    ("adaptivity without a maximum level",
     "subsection Adaptivity\n  set Interval = 5\nend\n", [],
     ["'Adaptivity/Maximum refinement level' (default value)", "below 'Geometry/Global refinement' (4)"]),
    ("unknown refinement criterion",
     LAYOUT + "end\nsubsection Adaptivity\n  set Interval = 5\n  set Maximum refinement level = 5\n"
     "  set Criteria = material interface, strain rates\nend\n", [],
     ["bad.prm:8:", "has 'strain rates'; expected 'material interface', 'viscosity', 'strain rate', 'velocity' or 'temperature'"]),
    ("adaptivity options without adaptation",
     "subsection Adaptivity\n  set Maximum refinement level = 6\nend\n", [],
     ["'Adaptivity/Interval' (default value)", "'Adaptivity/Maximum refinement level' would have no effect"]),
    ("temperature criterion without a temperature",
     "subsection Adaptivity\n  set Interval = 5\n  set Maximum refinement level = 6\n"
     "  set Criteria = temperature\nend\n", [],
     ["bad.prm:4:", "has 'temperature', but the scene has none"]),
    ("adaptive mesh whose cell limit is too large for the machine",
     "subsection Adaptivity\n  set Interval = 5\n  set Maximum refinement level = 12\n"
     "  set Maximum number of cells = 1000000000\n  set Criteria = strain rate\nend\n", [],
     ["bad.prm:4: 'Adaptivity/Maximum number of cells'", "gives a run too large for this machine",
      "about 1e+09 cells"]),
    ("extrapolated particle velocity with Euler",
     "subsection Particles\n  set Particles per cell = 16\n  set Advection scheme = Euler\n"
     "  set Advection velocity = extrapolated\nend\n", [],
     ["bad.prm:4: 'Particles/Advection velocity'", "the Euler scheme has only the stage",
      "set 'Particles/Advection scheme' to RK2 or RK4"]),
    ("extrapolated particle velocity with coupling iterations",
     "subsection Particles\n  set Particles per cell = 16\n  set Advection velocity = extrapolated\nend\n"
     "subsection Temperature\n  set Model temperature = true\n  set Coupling iterations = 3\nend\n", [],
     ["bad.prm:3: 'Particles/Advection velocity'", "'Temperature/Coupling iterations' above 1",
      "use one or the other"]),
    ("free surface on a face other than the top",
     "subsection Boundary conditions\n  set Left = free surface\nend\n", [],
     ["bad.prm:2: 'Boundary conditions/Left'", "only the Top face can be one"]),
    ("free-surface options without a free surface",
     "subsection Free surface\n  set Stabilisation theta = 1\nend\n", [],
     ["bad.prm:2: 'Free surface/Stabilisation theta'", "no face of 'Boundary conditions' is a free "
      "surface"]),
    ("topography diffusion without a free surface",
     "subsection Free surface\n  set Topography diffusivity = 1\nend\n", [],
     ["bad.prm:2: 'Free surface/Topography diffusivity'", "no face of 'Boundary conditions' is a "
      "free surface"]),
    ("surface load without a free surface",
     "subsection Free surface\n  set Surface load = 1e6\nend\n", [],
     ["bad.prm:2: 'Free surface/Surface load'", "no face of 'Boundary conditions' is a free "
      "surface"]),
    ("surface load that does not parse",
     "subsection Boundary conditions\n  set Top = free surface\nend\n"
     "subsection Free surface\n  set Surface load = 1e6 * exp(-(x - 0.5)^2\nend\n", [],
     ["bad.prm:5: 'Free surface/Surface load'"]),
    ("negative topography diffusivity",
     "subsection Boundary conditions\n  set Top = free surface\nend\n"
     "subsection Free surface\n  set Topography diffusivity = -1\nend\n", [],
     ["bad.prm:5: invalid value '-1' for 'Free surface/Topography diffusivity'", "expected"]),
    ("free surface over a bottom that moves",
     "subsection Boundary conditions\n  set Top = free surface\n  set Bottom = normal velocity\n"
     "  set Bottom velocity = 1\nend\n", [],
     ["bad.prm:3: 'Boundary conditions/Bottom'", "under a free surface"]),
    ("initial topography that does not parse",
     "subsection Boundary conditions\n  set Top = free surface\nend\n"
     "subsection Free surface\n  set Initial topography = 0.1 * cos(\nend\n", [],
     ["bad.prm:5: 'Free surface/Initial topography'"]),
]

# Input that runs, but not as the user may think: exit status 0 and one
# warning (rank 0 only) with these substrings. The runs are the built-in
# defaults (16 x 16 cells, one solve).
WARNING_CASES = [
    ("empty parameter file", "", [],
     ["'", "bad.prm' sets no parameter; running the built-in defaults"]),
    ("particle options of a file switched off by --set",
     "subsection Particles\n  set Particles per cell = 16\n  set Weights = linear\nend\n",
     ["--set", "Particles/Particles per cell=0"],
     ["--set 'Particles/Particles per cell'", "is 0: no particles", "'Particles/Weights'",
      "has no effect"]),
    ("particle options with particles per cell 0 written out",
     "subsection Particles\n  set Particles per cell = 0\n  set Split stretch = 2\n"
     "  set Initial layout = random\nend\n", [],
     ["bad.prm:2: 'Particles/Particles per cell'", "is 0: no particles",
      "'Particles/Initial layout', 'Particles/Split stretch' have no effect"]),
    ("Q1-P0 on a mesh with hanging nodes",
     "subsection Discretization\n  set Stokes element = Q1-P0\nend\n"
     "subsection Geometry\n  set Refinement regions = 1: x < 0.5\nend\n", [],
     ["bad.prm:2: 'Discretization/Stokes element'", "is Q1-P0 on a mesh with hanging nodes "
      "(Geometry/Refinement regions)", "Q2-P1disc has no such error"]),
    ("adaptivity options with the interval 0 written out",
     "subsection Adaptivity\n  set Interval = 0\n  set Maximum refinement level = 6\nend\n", [],
     ["bad.prm:2: 'Adaptivity/Interval'", "the mesh does not adapt",
      "'Adaptivity/Maximum refinement level' has no effect"]),
]

FORBIDDEN = ["Stacktrace", "stacktrace", "terminate called", "MPI_ABORT", "Aborted",
             "An error occurred in line", "internal error"]


def run_case(a, tmp, name, prm, extra, expected, status, kind):
    """Run one case in @p tmp (so that any output lands there): the exit
    @p status, one 'strata: KIND:' message (rank 0 only) with every
    @p expected substring. Returns the problems."""
    start = time.time()
    p = run.run(a.strata, prm, a.np, a.mpiexec, args=extra, check=False, cwd=tmp)
    seconds = time.time() - start
    err = p.stderr
    tag = "strata: %s:" % kind
    problems = checks.stop_problems(p, status, expected, FORBIDDEN if kind == "error" else (),
                                    tag, "message" if kind == "error" else kind)
    if kind == "error":
        if len(err) > 4000:
            problems.append("the message has %d characters" % len(err))
        shown = err.strip().splitlines()[0] if err.strip() else "(no message)"
    else:
        shown = next((line for line in err.splitlines() if tag in line), "(no warning)")
    print("%s %-48s %5.1f s  %s" % ("ok  " if not problems else "FAIL", name, seconds, shown))
    for pr in problems:
        print("       " + pr)
    return problems


def main():
    ap = options.parser(__doc__, prm=None, sets=False)
    ap.add_argument("--stride", type=int, default=1,
                    help="run every N-th error case only (the 2-rank run, where the messages "
                         "are the 1-rank run's and what is checked is that rank 0 alone "
                         "prints them)")
    a = ap.parse_args()

    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        os.makedirs(os.path.join(tmp, "scenes"))
        with open(os.path.join(tmp, "scenes", "one.prm"), "w") as f:
            f.write("set Dimension = 2\n")
        for index, (name, text, extra, expected) in enumerate(CASES):
            if index % a.stride:
                continue
            prm = os.path.join(tmp, "bad.prm" if text is not None else "missing.prm")
            if text is DIRECTORY:
                prm = os.path.join(tmp, "scenes")
            elif text is not None:
                with open(prm, "w", encoding="utf-8") as f:
                    f.write(text)
            with open(os.path.join(tmp, "base.prm"), "w") as f:
                f.write("subsection Geometry\n  set Global refinemnt = 2\nend\n")
            failures += bool(run_case(a, tmp, name, prm, extra, expected, 2, "error"))

        for name, text, extra, expected in WARNING_CASES:
            prm = os.path.join(tmp, "bad.prm")
            with open(prm, "w") as f:
                f.write(text)
            failures += bool(run_case(a, tmp, name, prm, extra, expected, 0, "warning"))
    print("%d failure(s) on %d rank(s)" % (failures, a.np))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
