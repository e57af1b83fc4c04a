# The standard view of a boilcht run, rendered to PNG with ParaView's Python:
#   pvbatch cases/view_paraview.py OUT_DIR [IMAGE.png]
# (pvbatch comes with ParaView; boilcht itself never needs it). Opens OUT_DIR/heater.pvd and
# OUT_DIR/fluid.pvd (whichever exist) together at their last frame, colours both by
# temperature_K on one shared scale, looks at the x-y plane (the wetted face is y = 0, the heater
# below, the fluid above) and writes IMAGE.png (default OUT_DIR/view.png). Only the fluid
# particles are vertex cells in fluid.vtp, so the wall and dummy layers do not hide the heater.
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, GetScalarBar,
                             PVDReader, ResetCamera, SaveScreenshot, Show, UpdatePipeline)

out_dir = sys.argv[1]
image = sys.argv[2] if len(sys.argv) > 2 else os.path.join(out_dir, "view.png")
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 800]
view.OrientationAxesVisibility = 0

shown = []
for name in ("heater.pvd", "fluid.pvd"):
    path = os.path.join(out_dir, name)
    if not os.path.exists(path):
        continue
    reader = PVDReader(FileName=path)
    times = reader.TimestepValues
    last = times[-1] if isinstance(times, (list, tuple)) and times else times
    UpdatePipeline(time=last, proxy=reader)
    view.ViewTime = last
    display = Show(reader, view)
    if name == "heater.pvd":
        display.SetRepresentationType("Surface")
        ColorBy(display, ("CELLS", "temperature_K"))
    else:
        display.SetRepresentationType("Points")
        display.PointSize = 4.0
        display.RenderPointsAsSpheres = 1
        ColorBy(display, ("POINTS", "temperature_K"))
    shown.append(display)

if not shown:
    sys.exit("view_paraview.py: %s holds neither heater.pvd nor fluid.pvd" % out_dir)

lut = GetColorTransferFunction("temperature_K")
lut.RescaleTransferFunctionToDataRange(True, False)
shown[0].SetScalarBarVisibility(view, True)
GetScalarBar(lut, view).Title = "temperature [K]"

view.InteractionMode = "2D"
view.CameraPosition = [0.0, 0.0, 1.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
ResetCamera(view)
SaveScreenshot(image, view, ImageResolution=[1200, 800])
print(image)
