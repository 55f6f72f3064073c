"""Opens a run's run.xdmf with ParaView (run by pvpython) the way a user would and prints, as
one JSON line, what ParaView read: the time steps, the cell arrays of the last one (name,
components, values) and what a stream tracer on `velocity` drew there. The test compares the
values with the run file.

usage: pvpython --force-offscreen-rendering paraview_check.py DIR/run.xdmf
"""
import json
import sys

from paraview import servermanager
from paraview.simple import StreamTracer, XDMFReader
from vtk.util.numpy_support import vtk_to_numpy

# The XDMF (Xdmf2) reader: ParaView's Xdmf3 readers, which OpenDataFile picks for .xdmf,
# read no attribute of a HyperSlab item.
reader = XDMFReader(FileNames=[sys.argv[1]])
times = list(reader.TimestepValues)
last = times[-1]
reader.UpdatePipeline(last)
image = servermanager.Fetch(reader)
cells = image.GetCellData()
arrays = {}
for i in range(cells.GetNumberOfArrays()):
    a = cells.GetArray(i)
    arrays[a.GetName()] = {"components": a.GetNumberOfComponents(),
                           "values": vtk_to_numpy(a).ravel().tolist()}

# Seeds on a line across the middle of the box, in the mid-plane of the one-cell-thick mesh.
x0, x1, y0, y1, z0, z1 = image.GetBounds()
tracer = StreamTracer(Input=reader, SeedType="Line")
tracer.Vectors = ["CELLS", "velocity"]
tracer.SeedType.Point1 = [x0 + 0.05 * (x1 - x0), (y0 + y1) / 2, (z0 + z1) / 2]
tracer.SeedType.Point2 = [x1 - 0.05 * (x1 - x0), (y0 + y1) / 2, (z0 + z1) / 2]
tracer.SeedType.Resolution = 20
tracer.MaximumStreamlineLength = x1 - x0
tracer.UpdatePipeline(last)
lines = servermanager.Fetch(tracer)
z = vtk_to_numpy(lines.GetPoints().GetData())[:, 2] if lines.GetNumberOfPoints() else []

print(json.dumps({
    "reader": reader.GetXMLName(),
    "class": image.GetClassName(),
    "times": times,
    "dimensions": list(image.GetDimensions()),
    "origin": list(image.GetOrigin()),
    "spacing": list(image.GetSpacing()),
    "vectors": cells.GetVectors().GetName() if cells.GetVectors() else None,
    "arrays": arrays,
    "stream_lines": lines.GetNumberOfCells(),
    "stream_points": lines.GetNumberOfPoints(),
    "stream_z": [float(min(z)), float(max(z))] if len(z) else [],
}))
