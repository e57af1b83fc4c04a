# The standard view of a boilcht run as a PNG, without ParaView and without a display:
#   /usr/bin/python3 cases/view_standard.py OUT_DIR [IMAGE.png]
# Reads the last frame of OUT_DIR/heater.pvd and OUT_DIR/fluid.pvd (whichever exist) with VTK's
# own XML readers (Debian python3-vtk9) and draws them with matplotlib's Agg back end (Debian
# python3-matplotlib): the x-y plane, both coloured by temperature_K on one shared scale, the
# heater's cells as they are and each cell of the fluid file (the fluid particles only: walls and
# dummies are points without cells) as a square of its own spacing_m. Writes IMAGE.png (default
# OUT_DIR/view.png) and prints what it drew. Debian 12's VTK renders only through an X server
# (vtkXOpenGLRenderWindow; no EGL or OSMesa), hence matplotlib for the picture.
import os
import sys
import xml.etree.ElementTree as ElementTree

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLRectilinearGridReader  # noqa: E402


def last_frame(pvd):
    """The file and time of the last DataSet a .pvd lists."""
    sets = ElementTree.parse(pvd).getroot().iter("DataSet")
    last = max(sets, key=lambda d: float(d.get("timestep")))
    return os.path.join(os.path.dirname(pvd), last.get("file")), float(last.get("timestep"))


def read(reader_type, path):
    reader = reader_type()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def heater_cells(path):
    grid = read(vtkXMLRectilinearGridReader, path)
    x = vtk_to_numpy(grid.GetXCoordinates())
    y = vtk_to_numpy(grid.GetYCoordinates())
    t = vtk_to_numpy(grid.GetCellData().GetArray("temperature_K")).reshape(len(y) - 1, len(x) - 1)
    return x, y, t


def fluid_cells(path):
    """Squares of the particles that carry a cell (what a viewer draws), their temperatures, and
    the number of points in the file."""
    poly = read(vtkXMLPolyDataReader, path)
    points = vtk_to_numpy(poly.GetPoints().GetData())
    data = poly.GetPointData()
    temperature = vtk_to_numpy(data.GetArray("temperature_K"))
    spacing = vtk_to_numpy(data.GetArray("spacing_m"))
    kind = vtk_to_numpy(data.GetArray("kind"))
    ids = vtk_to_numpy(poly.GetVerts().GetConnectivityArray()).astype(int)
    half = 0.5 * spacing[ids]
    cx, cy = points[ids, 0], points[ids, 1]
    squares = np.stack([np.stack([cx - half, cy - half], 1), np.stack([cx + half, cy - half], 1),
                        np.stack([cx + half, cy + half], 1), np.stack([cx - half, cy + half], 1)], 1)
    return squares, temperature[ids], kind[ids], len(points)


def main(out_dir, image):
    heater_pvd, fluid_pvd = os.path.join(out_dir, "heater.pvd"), os.path.join(out_dir, "fluid.pvd")
    heater = fluid = None
    time = 0.0
    if os.path.exists(heater_pvd):
        path, time = last_frame(heater_pvd)
        heater = heater_cells(path)
    if os.path.exists(fluid_pvd):
        path, time = last_frame(fluid_pvd)
        fluid = fluid_cells(path)
    if heater is None and fluid is None:
        sys.stderr.write("view_standard.py: %s holds neither heater.pvd nor fluid.pvd\n" % out_dir)
        return 2
    values = ([heater[2].ravel()] if heater else []) + ([fluid[1]] if fluid else [])
    low, high = min(v.min() for v in values), max(v.max() for v in values)
    if high == low:
        high = low + 1.0
    norm = matplotlib.colors.Normalize(low, high)
    corners = ([np.array([[heater[0][0], heater[1][0]], [heater[0][-1], heater[1][-1]]])] if heater else []) + \
        ([fluid[0].reshape(-1, 2)] if fluid else [])
    (x0, y0), (x1, y1) = np.concatenate(corners).min(0), np.concatenate(corners).max(0)
    ratio = (y1 - y0) / (x1 - x0)
    fig, ax = plt.subplots(figsize=(5.5, 7) if ratio > 1.5 else (9, 5) if ratio < 0.67 else (8, 6))
    mappable = None
    if heater:
        x, y, t = heater
        mappable = ax.pcolormesh(x, y, t, cmap="inferno", norm=norm, shading="flat")
    if fluid:
        squares, t, _, _ = fluid
        cells = PolyCollection(squares, array=t, cmap="inferno", norm=norm, linewidths=0)
        ax.add_collection(cells)
        mappable = cells
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    # True proportions unless the picture would be a thread (the coupled scenes are 1-D strips):
    # then the long side is drawn at twice the short one and the label says how much the short grew.
    xlabel, ylabel = "x [m]", "y [m] (wetted face y = 0)"
    if 0.25 <= ratio <= 4.0:
        ax.set_aspect("equal")
    else:
        ax.set_box_aspect(2.0 if ratio > 4.0 else 0.5)
        if ratio > 4.0:
            xlabel += " (widened %.3g x)" % (ratio / 2.0)
        else:
            ylabel += " (heightened %.3g x)" % (0.5 / ratio)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title("t = %.6g s" % time)
    fig.colorbar(mappable, ax=ax, label="temperature [K]")
    fig.tight_layout()
    fig.savefig(image, dpi=110)
    if heater:
        print("heater: %d cells" % heater[2].size)
    if fluid:
        print("fluid: %d particles drawn of %d points, kinds drawn: %s" %
              (len(fluid[1]), fluid[3], " ".join(str(k) for k in sorted(set(fluid[2].tolist())))))
    print("temperature scale: %.6g K to %.6g K" % (low, high))
    print(image)
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: view_standard.py OUT_DIR [IMAGE.png]")
    sys.exit(main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else os.path.join(sys.argv[1], "view.png")))
