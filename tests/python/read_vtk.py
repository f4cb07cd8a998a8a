#!/usr/bin/python3
"""Reads VTK XML files with VTK's own readers and prints what they contain as JSON.

Usage: read_vtk.py FILE...   (.vtu, .vtp, .vti, or .pvd collections)

The output is one JSON object {"files": {FILE: result}}. A result holds the dataset kind,
point and cell counts, every point and cell data array (type, components, all values), the
point coordinates, the cells' point ids and types (or the image geometry), and "errors":
whatever VTK reported while reading (empty when the file read cleanly). A .pvd collection
is parsed with xml.etree and each referenced file is read the same way.

Exit status: 0 when every file read cleanly, 1 when any reported errors, 2 on bad usage,
3 when the vtk module cannot be imported (install the Debian package python3-vtk9).
This script is for the system interpreter /usr/bin/python3, which python3-vtk9 serves.
"""
import json
import os
import sys
import xml.etree.ElementTree as ET

try:
    import vtk
except ImportError as exc:  # pragma: no cover - depends on the machine
    sys.stderr.write(
        "read_vtk.py: cannot import the vtk module into %s (%s); install the Debian "
        "package python3-vtk9\n" % (sys.executable, exc))
    sys.exit(3)

# Collect every VTK message instead of printing it.
_messages = vtk.vtkStringOutputWindow()
vtk.vtkOutputWindow.SetInstance(_messages)


_consumed = [0]


def _take_messages():
    """Messages VTK reported since the last call."""
    text = _messages.GetOutput() or ""
    new = text[_consumed[0]:]
    _consumed[0] = len(text)
    return new


def _array(arr):
    n = arr.GetNumberOfTuples() * arr.GetNumberOfComponents()
    integral = arr.GetDataType() not in (vtk.VTK_FLOAT, vtk.VTK_DOUBLE)
    values = [arr.GetValue(k) for k in range(n)]
    if integral:
        values = [int(v) for v in values]
    return {
        "type": arr.GetDataTypeAsString(),
        "components": arr.GetNumberOfComponents(),
        "tuples": arr.GetNumberOfTuples(),
        "values": values,
    }


def _arrays(data):
    out = {}
    for k in range(data.GetNumberOfArrays()):
        arr = data.GetAbstractArray(k)
        out[arr.GetName()] = _array(arr)
    return out


def _read_dataset(path):
    ext = os.path.splitext(path)[1].lower()
    readers = {
        ".vtu": vtk.vtkXMLUnstructuredGridReader,
        ".vtp": vtk.vtkXMLPolyDataReader,
        ".vti": vtk.vtkXMLImageDataReader,
    }
    if ext not in readers:
        return {"errors": "unknown extension %r" % ext}
    if not os.path.isfile(path):
        return {"errors": "no such file: %s" % path}
    _take_messages()
    reader = readers[ext]()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    result = {
        "kind": data.GetClassName().replace("vtk", "", 1),
        "points": data.GetNumberOfPoints(),
        "cells": data.GetNumberOfCells(),
        "point_arrays": _arrays(data.GetPointData()),
        "cell_arrays": _arrays(data.GetCellData()),
    }
    if ext == ".vti":
        result["dimensions"] = list(data.GetDimensions())
        result["origin"] = list(data.GetOrigin())
        result["spacing"] = list(data.GetSpacing())
    else:
        pts = data.GetPoints()
        result["coordinates"] = _array(pts.GetData())["values"] if pts is not None else []
        cell_points, cell_types = [], []
        for c in range(data.GetNumberOfCells()):
            cell = data.GetCell(c)
            ids = cell.GetPointIds()
            cell_points.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
            cell_types.append(data.GetCellType(c))
        result["cell_points"] = cell_points
        result["cell_types"] = cell_types
    errors = _take_messages()
    if reader.GetErrorCode() != 0:
        errors += "reader error code %d\n" % reader.GetErrorCode()
    result["errors"] = errors
    return result


def _read_collection(path):
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as exc:
        return {"kind": "Collection", "datasets": [], "errors": str(exc)}
    errors = ""
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        errors += "not a VTK collection\n"
    folder = os.path.dirname(path)
    datasets = []
    for ds in root.iter("DataSet"):
        file_attr = ds.get("file", "")
        data = _read_dataset(os.path.join(folder, file_attr))
        errors += data.get("errors", "")
        datasets.append({
            "timestep": float(ds.get("timestep", "nan")),
            "part": int(ds.get("part", "0")),
            "file": file_attr,
            "data": data,
        })
    return {"kind": "Collection", "datasets": datasets, "errors": errors}


def main(argv):
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    files = {}
    ok = True
    for path in argv[1:]:
        if path.lower().endswith(".pvd"):
            result = _read_collection(path)
        else:
            result = _read_dataset(path)
        ok = ok and not result.get("errors")
        files[path] = result
    json.dump({"vtk_version": vtk.vtkVersion.GetVTKVersion(), "files": files}, sys.stdout)
    sys.stdout.write("\n")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
