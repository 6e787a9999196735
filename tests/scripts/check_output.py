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
        strata_run.run(a.strata, a.prm, a.np, a.mpiexec,
                       ["Output directory=" + out,
                        "Geometry/Global refinement=%d" % refinement])

        pvd = os.path.join(out, "solution.pvd")
        check(os.path.exists(pvd), "solution.pvd written")
        datasets = ET.parse(pvd).getroot().findall(".//DataSet")
        check(len(datasets) == 1, "the PVD lists %d output step(s)" % len(datasets))
        pvtu = os.path.join(out, datasets[0].get("file"))
        check(os.path.exists(pvtu), "the PVD points at an existing %s" % datasets[0].get("file"))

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

        rows = strata_run.read_statistics(out)
        check(len(rows) == 1, "statistics.csv has one row")
        for column in ["step", "time", "dofs", "outer_iterations", "inner_iterations",
                       "residual", "vrms"]:
            check(column in rows[0], "statistics.csv has column %s" % column)

        # The resolved parameters reproduce the run.
        again = os.path.join(tmp, "again")
        strata_run.run(a.strata, os.path.join(out, "parameters.prm"), 1, a.mpiexec,
                       ["Output directory=" + again])
        vrms = strata_run.read_statistics(again)[0]["vrms"]
        check(abs(vrms - rows[0]["vrms"]) <= 1e-6 * rows[0]["vrms"],
              "parameters.prm runs again to the same vrms (%.8e vs %.8e)" % (vrms, rows[0]["vrms"]))
    print("%d failure(s)" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
