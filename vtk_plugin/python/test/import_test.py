"""vgvtk and vgvtktesting import beside VTK's own modules and their classes are real VTK
classes (no DDS).

Run with PYTHONPATH holding vgvtk (the build's python/ folder): python3 import_test.py
"""
import sys

import vtk
import vgvtk
import vgvtktesting
import vgvtk_unittest

CLASSES = ["vgInteractorStyleTracker", "vgTrackerInputSource", "vgSceneView", "vgManipulator",
           "vgNavigator", "vgLaserSelector", "vgHeadTracker", "vgStatusOverlay", "vgPickLocators"]
TESTING_CLASSES = ["vgInteractionPlayer", "vgInteractionCheck"]


def main():
    failures = []

    def check(ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            failures.append(what)

    for name in CLASSES:
        check(hasattr(vgvtk, name), "vgvtk." + name)
    style = vgvtk.vgInteractorStyleTracker()
    check(style.GetClassName() == "vgInteractorStyleTracker", "GetClassName")
    # The VTK base classes are vtkmodules' own types: a vg style is a vtkInteractorStyle3D.
    check(isinstance(style, vtk.vtkInteractorStyle3D), "isinstance(style, vtkInteractorStyle3D)")
    check(style.IsA("vtkInteractorObserver") == 1, "IsA('vtkInteractorObserver')")
    # Objects cross between the modules: a vg object from a VTK pointer and back.
    source = style.GetInputSource()
    check(isinstance(source, vgvtk.vgTrackerInputSource), "GetInputSource() type")
    check(source.GetReceivedCount() == 0 and source.GetAcceptedCount() == 0, "counters start at 0")
    check(isinstance(style.GetManipulator().GetCursorActor(), vtk.vtkActor), "cursor is a vtkActor")
    check(style.GetRoleState("manipulate") == "no samples", "role 'manipulate' has no samples")
    check(style.GetRoleState("head") == "off", "role 'head' is off by default")
    check(style.IsAttached() is False, "not attached")
    # Refused arguments are reported and change nothing: None interactor, None renderer.
    renderer = vtk.vtkRenderer()
    check(vgvtk.vgInteractorStyleTracker.Attach(None, renderer) is None,
          "Attach(None, ...) -> None")
    check(style.AttachTo(vtk.vtkRenderWindowInteractor(), renderer) is False,
          "AttachTo a renderer not in the interactor's window -> False")
    check(style.GetAppliedCount() == 0 and style.GetMove3DEventCount() == 0, "nothing applied")
    # vgvtktesting: the player takes a vgvtk style and gives it back as one.
    for name in TESTING_CLASSES:
        check(hasattr(vgvtktesting, name), "vgvtktesting." + name)
    player = vgvtktesting.vgInteractionPlayer()
    check(isinstance(player, vtk.vtkObject), "a player is a vtkObject")
    player.SetTracker(style)
    check(isinstance(player.GetTracker(), vgvtk.vgInteractorStyleTracker) and
          player.GetTracker() is style, "player.GetTracker() is the style")
    player.SetTracker(None)
    check(hasattr(source, "PushJsonLine") and not hasattr(player, "AddSample"),
          "plain-argument push wrapped, struct overloads not")
    check(issubclass(vgvtk_unittest.InteractionTestCase, vgvtk_unittest.unittest.TestCase),
          "vgvtk_unittest.InteractionTestCase")
    print("vgvtk: %d classes, vgvtktesting: %d classes, %d failure(s)"
          % (len(CLASSES), len(TESTING_CLASSES), len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
