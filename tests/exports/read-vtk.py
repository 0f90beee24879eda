"""Reads VTK files with the real VTK and prints what they hold as JSON (tests/exports/tools.ts, readVtkFiles).

usage: /usr/bin/python3 read-vtk.py FILE...
Prints a JSON list, one object per file. The reader is chosen by the extension (.vts, .vtu, .vtp; .vtk: structured grid or polydata, as the file says).
Each object is {"type", "dimensions" (structured grids), "points": [[x, y, z], ...], "arrays": {name: [[...], ...]},
"cells": [[i, j, k], ...], "cellTypes": [...]}; floats in Python's shortest round-trip form. Any error VTK reports
makes the exit status 1.
"""
import json
import sys

import vtk



def read(path):
    errors = []

    def on_error(obj, event):
        errors.append(event + " in " + path)

    ext = path.rsplit(".", 1)[-1].lower()
    if ext == "vts":
        reader = vtk.vtkXMLStructuredGridReader()
    elif ext == "vtu":
        reader = vtk.vtkXMLUnstructuredGridReader()
    elif ext == "vtp":
        reader = vtk.vtkXMLPolyDataReader()
    elif ext == "vtk":
        with open(path) as f:
            head = f.read(4096)
        reader = vtk.vtkStructuredGridReader() if "STRUCTURED_GRID" in head else vtk.vtkPolyDataReader()
    else:
        sys.exit("read-vtk.py: unknown extension " + ext)
    reader.AddObserver("ErrorEvent", on_error)
    reader.AddObserver("WarningEvent", on_error)
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if errors or data is None:
        sys.exit("read-vtk.py: VTK reported " + ", ".join(errors or ["no data"]))

    out = {"type": data.GetClassName()}
    if hasattr(data, "GetDimensions"):
        out["dimensions"] = list(data.GetDimensions())
    out["points"] = [list(data.GetPoint(i)) for i in range(data.GetNumberOfPoints())]
    pd = data.GetPointData()
    arrays = {}
    for a in range(pd.GetNumberOfArrays()):
        arr = pd.GetArray(a)
        arrays[arr.GetName()] = [list(arr.GetTuple(i)) for i in range(arr.GetNumberOfTuples())]
    out["arrays"] = arrays
    out["vectors"] = pd.GetVectors().GetName() if pd.GetVectors() is not None else None
    out["scalars"] = pd.GetScalars().GetName() if pd.GetScalars() is not None else None
    if not hasattr(data, "GetDimensions"):
        cells = []
        types = []
        for c in range(data.GetNumberOfCells()):
            cell = data.GetCell(c)
            ids = cell.GetPointIds()
            cells.append([ids.GetId(i) for i in range(ids.GetNumberOfIds())])
            types.append(cell.GetCellType())
        out["cells"] = cells
        out["cellTypes"] = types
    return out


json.dump([read(p) for p in sys.argv[1:]], sys.stdout)
