"""The field and particle output (fields/*.pvtu) read with VTK's own XML
reader (Debian's python3-vtk9; run with /usr/bin/python3). vtk and numpy
are imported when a function needs them.

  outputs(directory, kind)   {step: file} of fields/KIND_NNNNN.pvtu
  read_grid(path)            the vtkUnstructuredGrid of a .pvtu
  read(path)                 its points and point data as numpy arrays
  material_names(dataset)    the field data 'material_names'
"""

import glob
import os
import re


def outputs(directory, kind="particles"):
    """The output steps of one kind ('solution' or 'particles') in a run's
    @p directory: {step: path of fields/KIND_NNNNN.pvtu}."""
    files = glob.glob(os.path.join(directory, "fields", kind + "_*.pvtu"))
    return {int(re.findall(r"(\d+)\.pvtu$", f)[0]): f for f in files}


def read_grid(path):
    """The vtkUnstructuredGrid of a .pvtu (or .vtu) file."""
    import vtk
    reader = vtk.vtkXMLPUnstructuredGridReader() if path.endswith(".pvtu") \
        else vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def read(path):
    """The points (n x 3) and the point data ({name: array}) of a .pvtu
    file, as numpy arrays."""
    from vtk.util.numpy_support import vtk_to_numpy
    grid = read_grid(path)
    points = vtk_to_numpy(grid.GetPoints().GetData())
    data = grid.GetPointData()
    fields = {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i))
              for i in range(data.GetNumberOfArrays())}
    return points, fields


def material_names(dataset):
    """The field data 'material_names' of a VTK dataset, as a list (None
    if it has none)."""
    array = dataset.GetFieldData().GetAbstractArray("material_names")
    if array is None:
        return None
    return [array.GetValue(i) for i in range(array.GetNumberOfValues())]
