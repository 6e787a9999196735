#!/usr/bin/env python3
"""Run a small scene and read what it wrote with an independent reader
(VTK's own XML readers, from Debian's python3-vtk9), so that the files are
known to open in ParaView; check statistics.csv and that the resolved
parameters.prm runs again to the same result."""

import importlib.util
import os
import re
import sys
import tempfile
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "contrib"))
from strata_tools import checks, options, run, statistics, vtu  # noqa: E402

CHECKS = checks.Checks()
check = CHECKS.check


def check_stress_names(a, tmp):
    """Particle stress components carry the names of statistics.csv
    (stress_xx, not stress_0), and their values agree with its means."""
    out = os.path.join(tmp, "viscoelastic")
    rows = run.Strata.from_args(a).statistics(
        out, ["Time/Maximum number of steps=2", "Time/End time=0", "Output/Interval=1"],
        prm=a.viscoelastic_prm, fields=True)
    datasets = ET.parse(os.path.join(out, "solution.pvd")).getroot().findall(".//DataSet")
    last = [d.get("file") for d in datasets if d.get("part") == "1"][-1]
    particles = vtu.read_grid(os.path.join(out, last))
    pdata = particles.GetPointData()
    names = [pdata.GetArrayName(i) for i in range(pdata.GetNumberOfArrays())]
    check(not any(n.startswith("stress_") and n[7:].isdigit() for n in names),
          "no numbered stress components in the particle output: %s" % names)
    scale = max(abs(rows[-1].get("stress_%s_mean" % c) or 0) for c in ["xx", "yy", "xy"])
    for c in ["xx", "yy", "xy"]:
        array = pdata.GetArray("stress_" + c)
        check(array is not None, "particle property stress_%s present" % c)
        if array is None or "stress_%s_mean" % c not in rows[-1]:
            check(False, "statistics.csv has stress_%s_mean" % c)
            continue
        n = array.GetNumberOfTuples()
        mean = sum(array.GetValue(i) for i in range(n)) / n
        expected = rows[-1]["stress_%s_mean" % c]
        # Uniform pure shear: every particle has the mean stress (VTU: float32).
        check(abs(mean - expected) <= 1e-5 * scale and scale > 0,
              "particle stress_%s (mean %.6e) is statistics.csv's stress_%s_mean (%.6e)"
              % (c, mean, c, expected))
    check(vtu.material_names(particles) == ["rock"],
          "the particles' field data names the material: %s" % vtu.material_names(particles))


def check_partition_line(stdout, ranks):
    """On several ranks the start-up prints the partition (doc/scaling.md):
    on 2 ranks the owned DoFs of the two add up to all DoFs, and each rank
    has ghosts, fewer than it owns."""
    m = re.search(r"(\d+) DoFs \(", stdout)
    part = re.search(r"Partition: owned DoFs per rank (\d+) to (\d+), ghost DoFs per rank "
                     r"(\d+) to (\d+) \(at most ([0-9.]+)% of the rank's owned\)", stdout)
    if ranks == 1:
        check(part is None, "no partition line on one rank")
        return
    check(m is not None and part is not None, "the start-up prints the partition: %s"
          % (part.group(0) if part else "(missing)"))
    if ranks == 2 and m and part:
        owned = int(part.group(1)) + int(part.group(2))
        check(owned == int(m.group(1)), "the owned DoFs of the 2 ranks add up to the %s DoFs "
              "(%d)" % (m.group(1), owned))
        check(0 < int(part.group(3)) <= int(part.group(4)) and float(part.group(5)) < 100,
              "each rank has ghosts, fewer than it owns")


def main():
    ap = options.parser(__doc__, np=2, sets=False)
    ap.add_argument("--viscoelastic-prm",
                    help="a scene with stress on the particles: check its component names")
    a = ap.parse_args()
    if importlib.util.find_spec("vtk") is None:
        raise SystemExit("check_output.py reads the output with python3-vtk9: run it with "
                         "/usr/bin/python3")
    strata = run.Strata.from_args(a)

    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run")
        refinement = 4
        steps = 2
        p = strata.run(["Geometry/Global refinement=%d" % refinement,
                        "Time/Maximum number of steps=%d" % steps, "Output/Interval=1",
                        "Output directory=" + out])
        rows = statistics.read(out)
        check_partition_line(p.stdout, a.np)

        pvd = os.path.join(out, "solution.pvd")
        check(os.path.exists(pvd), "solution.pvd written")
        datasets = ET.parse(pvd).getroot().findall(".//DataSet")
        parts = sorted({d.get("part") for d in datasets})
        check(len(datasets) == 2 * (steps + 1) and parts == ["0", "1"],
              "the PVD lists %d datasets in parts %s (fields and particles of %d steps)"
              % (len(datasets), parts, steps + 1))
        times = [float(d.get("timestep")) for d in datasets if d.get("part") == "0"]
        check(times == sorted(times) and len(set(times)) == steps + 1,
              "the PVD times increase: %s" % times)
        for d in datasets:
            check(os.path.exists(os.path.join(out, d.get("file"))),
                  "the PVD points at an existing %s" % d.get("file"))
        pvtu = os.path.join(out, datasets[0].get("file"))

        grid = vtu.read_grid(pvtu)
        n_cells = 4 ** refinement * 4  # Q2 patches: 2 x 2 sub-cells per cell
        check(grid.GetNumberOfCells() == n_cells,
              "VTK reads %d cells (expected %d)" % (grid.GetNumberOfCells(), n_cells))
        n_points = grid.GetNumberOfPoints()
        data = grid.GetPointData()
        expected = {"velocity": 3, "pressure": 1, "strain_rate_II": 1, "viscosity": 1,
                    "density": 1, "material": 1, "rank": 1}
        for name, components in expected.items():
            array = data.GetArray(name)
            check(array is not None, "field %s present" % name)
            if array is None:
                continue
            check(array.GetNumberOfComponents() == components
                  and array.GetNumberOfTuples() == n_points,
                  "field %s has %d component(s) on all %d points"
                  % (name, array.GetNumberOfComponents(), n_points))

        def values(name):
            array = data.GetArray(name)
            return {round(array.GetValue(i), 6) for i in range(array.GetNumberOfTuples())}
        check(values("material") == {0.0, 1.0}, "material takes the values 0 and 1")
        check(values("rank") == set(float(r) for r in range(a.np)),
              "every one of %d ranks wrote its piece" % a.np)
        density = values("density")
        check(min(density) == 1.0 and max(density) == 1.1,
              "density spans the two material values (%g to %g; cells cut by "
              "the block hold means)" % (min(density), max(density)))
        speed = data.GetArray("velocity").GetMaxNorm()
        check(speed > 0, "the block moves (max |u| = %.3e)" % speed)
        check(vtu.material_names(grid) == ["fluid", "block"],
              "the fields' field data names the materials 0, 1: %s" % vtu.material_names(grid))

        # The particles of the last step.
        particle_file = [d.get("file") for d in datasets if d.get("part") == "1"][-1]
        particles = vtu.read_grid(os.path.join(out, particle_file))
        check(particles.GetNumberOfPoints() == int(rows[-1]["particles"]),
              "VTK reads %d particles, as statistics.csv counts"
              % particles.GetNumberOfPoints())
        pdata = particles.GetPointData()
        for name in ["material", "reference_weight", "weight"]:
            array = pdata.GetArray(name)
            check(array is not None and array.GetNumberOfTuples() == particles.GetNumberOfPoints(),
                  "particle property %s on every particle" % name)
        check(vtu.material_names(particles) == ["fluid", "block"],
              "the particles' field data names the materials: %s" % vtu.material_names(particles))
        weights = pdata.GetArray("weight")
        total = sum(weights.GetValue(i) for i in range(weights.GetNumberOfTuples()))
        check(abs(total - 1.0) < 1e-6,  # VTU stores 32-bit floats
              "the particle weights add up to the box volume (%.9f)" % total)

        check(len(rows) == steps + 1, "statistics.csv has a row per step")
        for column in ["step", "time", "dofs", "outer_iterations", "inner_iterations",
                       "residual", "vrms", "particles", "particles_min_per_cell",
                       "particles_added", "particles_lost"]:
            check(column in rows[0], "statistics.csv has column %s" % column)

        # The resolved parameters reproduce the run.
        vrms = strata.statistics(os.path.join(tmp, "again"), prm=os.path.join(out, "parameters.prm"),
                                 np=1)[-1]["vrms"]
        check(abs(vrms - rows[-1]["vrms"]) <= 1e-6 * rows[-1]["vrms"],
              "parameters.prm runs again to the same vrms (%.8e vs %.8e)" % (vrms, rows[-1]["vrms"]))

        if a.viscoelastic_prm:
            check_stress_names(a, tmp)
    return CHECKS.finish()


if __name__ == "__main__":
    sys.exit(main())
