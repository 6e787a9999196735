#!/usr/bin/env python3
"""Run a small scene and read what it wrote with an independent reader
(VTK's own XML readers, from Debian's python3-vtk9), so that the files are
known to open in ParaView; check statistics.csv and that the resolved
parameters.prm runs again to the same result."""

import argparse
import os
import sys
import tempfile
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(__file__))
import strata_run  # noqa: E402

failures = 0


def check(ok, message):
    global failures
    print(("ok   " if ok else "FAIL ") + message)
    failures += not ok


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--strata", required=True)
    ap.add_argument("--prm", required=True)
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--mpiexec", default="mpiexec")
    a = ap.parse_args()
    import vtk  # python3-vtk9; run with /usr/bin/python3

    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run")
        refinement = 4
        steps = 2
        strata_run.run(a.strata, a.prm, a.np, a.mpiexec,
                       ["Output directory=" + out,
                        "Geometry/Global refinement=%d" % refinement,
                        "Time/Maximum number of steps=%d" % steps,
                        "Output/Interval=1"])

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

        reader = vtk.vtkXMLPUnstructuredGridReader()
        reader.SetFileName(pvtu)
        reader.Update()
        grid = reader.GetOutput()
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

        # The particles of the last step.
        particle_file = [d.get("file") for d in datasets if d.get("part") == "1"][-1]
        reader = vtk.vtkXMLPUnstructuredGridReader()
        reader.SetFileName(os.path.join(out, particle_file))
        reader.Update()
        particles = reader.GetOutput()
        rows = strata_run.read_statistics(out)
        check(particles.GetNumberOfPoints() == int(rows[-1]["particles"]),
              "VTK reads %d particles, as statistics.csv counts"
              % particles.GetNumberOfPoints())
        pdata = particles.GetPointData()
        for name in ["material", "reference_weight", "weight"]:
            array = pdata.GetArray(name)
            check(array is not None and array.GetNumberOfTuples() == particles.GetNumberOfPoints(),
                  "particle property %s on every particle" % name)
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
        again = os.path.join(tmp, "again")
        strata_run.run(a.strata, os.path.join(out, "parameters.prm"), 1, a.mpiexec,
                       ["Output directory=" + again])
        vrms = strata_run.read_statistics(again)[-1]["vrms"]
        check(abs(vrms - rows[-1]["vrms"]) <= 1e-6 * rows[-1]["vrms"],
              "parameters.prm runs again to the same vrms (%.8e vs %.8e)" % (vrms, rows[-1]["vrms"]))
    print("%d failure(s)" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
