"""Interaction tests of a plain Python VTK application (docs/vtk.md, "Python"), the example of
vgvtktesting and vgvtk_unittest.

The application knows nothing of Vision Graph's scenes: a cube and a sphere, VTK's trackball
style, a vtkBoxWidget2, an off-screen window. The tracker input is attached to it, and a
vgInteractionPlayer plays scripted timelines (JSONL lines) into it: the 6-DOF mouse grabs the
cube, carries and turns it and lets go; it moves the box widget; the laser selects and drags
the sphere. Each test runs in-process (InProcess: no DDS) and over loopback DDS (OverDds: the
player publishes as a tracker process would, the style's listener receives; CTest's
VG_TEST_DOMAIN). The tracker's frame is the application's world (SetPhysicalToWorldMatrix
with the identity), so the timeline's positions are world positions.

  VG_TEST_DOMAIN=N python3 interaction_test.py [-v]   (under Xvfb; PYTHONPATH: build/python)
  VG_UPDATE_REFERENCES=1 ...                            writes references/*.png instead
"""
import math
import os
import pathlib
import tempfile
import unittest

import vtk
import vgvtk
import vgvtk_unittest

HERE = pathlib.Path(__file__).resolve().parent
REFERENCES = HERE / "references"
SIZE = (400, 300)


class PlainApplication:
    """What a VTK developer writes: two actors, a trackball style, a box widget."""

    def __init__(self):
        self.cube = self.actor(vtk.vtkCubeSource(), (0.2, 0.0, 0.0), (0.8, 0.3, 0.2))
        self.cube.GetMapper().GetInputAlgorithm().SetXLength(0.1)
        self.cube.GetMapper().GetInputAlgorithm().SetYLength(0.1)
        self.cube.GetMapper().GetInputAlgorithm().SetZLength(0.1)
        sphere = vtk.vtkSphereSource()
        sphere.SetRadius(0.05)
        sphere.SetThetaResolution(32)
        sphere.SetPhiResolution(32)
        self.sphere = self.actor(sphere, (-0.2, 0.0, 0.0), (0.2, 0.5, 0.9))
        self.renderer = vtk.vtkRenderer()
        self.renderer.AddActor(self.cube)
        self.renderer.AddActor(self.sphere)
        camera = self.renderer.GetActiveCamera()
        camera.SetPosition(0, 0, 1.5)
        camera.SetFocalPoint(0, 0, 0)
        camera.SetViewUp(0, 1, 0)
        self.renderer.ResetCameraClippingRange()
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(*SIZE)
        self.window.AddRenderer(self.renderer)
        self.interactor = vtk.vtkRenderWindowInteractor()
        self.interactor.SetRenderWindow(self.window)
        self.trackball = vtk.vtkInteractorStyleTrackballCamera()
        self.interactor.SetInteractorStyle(self.trackball)
        self.box_rep = vtk.vtkBoxRepresentation()
        self.box_rep.SetPlaceFactor(1.0)
        self.box_rep.PlaceWidget([-0.05, 0.05, 0.15, 0.25, -0.05, 0.05])
        self.box = vtk.vtkBoxWidget2()
        self.box.SetInteractor(self.interactor)
        self.box.SetRepresentation(self.box_rep)
        self.box.On()
        self.window.Render()

    @staticmethod
    def actor(source, position, color):
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputConnection(source.GetOutputPort())
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        actor.SetPosition(*position)
        actor.GetProperty().SetColor(*color)
        return actor

    def screen_pixel(self, world, screen_px=(1024, 768)):
        """The laser screen's pixel (top-left origin) that shows world point `world`."""
        self.renderer.SetWorldPoint(*world, 1.0)
        self.renderer.WorldToDisplay()
        x, y, _ = self.renderer.GetDisplayPoint()
        return x / SIZE[0] * screen_px[0], (SIZE[1] - y) / SIZE[1] * screen_px[1]


class InProcess(vgvtk_unittest.InteractionTestCase):
    """The timelines through the style's in-process input source (no DDS)."""

    def attach(self, app):
        style = vgvtk.vgInteractorStyleTracker()
        self.assertTrue(style.AttachTo(app.interactor, app.renderer))
        return style

    def setUp(self):
        super().setUp()
        self.app = PlainApplication()
        self.style = self.attach(self.app)
        self.style.SetPhysicalToWorldMatrix(vtk.vtkMatrix4x4())  # tracker frame = world
        self.player.SetTracker(self.style)
        self.samples = vgvtk_unittest.Samples()
        self.picked = []
        self.style.AddObserver("PickEvent", self.on_pick)

    @vtk.calldata_type(vtk.VTK_OBJECT)
    def on_pick(self, caller, event, actor):
        self.picked.append(actor)

    def tearDown(self):
        self.player.SetTracker(None)
        self.style.Detach()
        super().tearDown()

    def add(self, *lines):
        for line in lines:
            self.assertAdded(self.player, line)

    def hand(self, position, rotation_deg=(0, 0, 0)):
        return self.samples.pose6("mouse6d", position, rotation_deg)

    def test_grab_carries_and_turns_the_cube(self):
        # The cube's top face (y = 0.05); 6 cm along +x while turning 30 degrees about z.
        self.add(self.hand((0.2, 0.05, 0)), self.samples.trigger("mouse6d", True))
        for k in range(1, 4):
            self.add(self.hand((0.2 + 0.02 * k, 0.05, 0), (0, 0, 10 * k)))
        self.add(self.samples.trigger("mouse6d", False), self.hand((0, -0.3, 0)))
        self.assertPlayed(self.player, self.player.PlayUntil(2))
        self.assertIs(self.style.GetManipulator().GetGrabbed(), self.app.cube)
        self.assertEqual(self.picked, [self.app.cube])
        self.assertPlayed(self.player, self.player.PlayAll())
        self.assertIsNone(self.style.GetManipulator().GetGrabbed())
        # hand * inv(hand at grab) * cube at grab: (0.26, 0.05, 0) + Rz(30) (0, -0.05, 0).
        self.assertPropAt(self.app.cube, (0.285, 0.05 - 0.05 * 3 ** 0.5 / 2, 0), 1e-9)
        self.assertPropRotation(self.app.cube, (0, 0, 30), 1e-6)
        self.assertEqual(self.app.cube.GetPosition(), (0.2, 0.0, 0.0))  # composed, not written
        self.assertPropAt(self.app.sphere, (-0.2, 0, 0), 0)
        self.assertEqual(self.player.GetPlayedSamples(), 7)
        self.assertAlmostEqual(self.player.GetReplayTime(), 6 / 60.0, delta=1e-6)
        self.assertEqual(self.style.GetRoleState("manipulate"), "tracking")

    def test_samples_rotation_is_the_records_euler_order(self):
        # Grabbed at its centre with the hand's identity pose, the cube turns exactly as the
        # hand: Samples' quaternion of R = Rx Ry Rz is the rotation PropRotation reads back.
        turn = (20.0, -35.0, 50.0)
        self.add(self.hand((0.2, 0, 0)), self.samples.trigger("mouse6d", True),
                 self.hand((0.2, 0, 0), turn), self.samples.lost("mouse6d"))
        self.assertPlayed(self.player, self.player.PlayAll())
        self.assertPropRotation(self.app.cube, turn, 1e-6)
        self.assertPropAt(self.app.cube, (0.2, 0, 0), 1e-12)
        self.assertEqual(self.style.GetRoleState("manipulate"), "lost")

    def test_a_check_that_is_off_fails_with_its_detail(self):
        self.assertNotPassed(self.check.PropAt(self.app.cube, 0.21, 0, 0, 0.001))
        self.assertIn("10 mm from", self.check.GetDetail())
        self.assertNotPassed(self.check.PropRotation(self.app.cube, 0, 0, 5, 1))
        self.assertIn("5 deg from", self.check.GetDetail())
        with self.assertRaises(AssertionError) as failed:
            self.assertPropAt(self.app.sphere, (0, 0, 0), 0.001)
        self.assertIn("200 mm from (0, 0, 0)", str(failed.exception))

    def test_the_box_widget_follows_the_hand(self):
        before = self.app.box_rep.GetBounds()
        # Inside the box: the widget takes the press before the grab; 5 cm right, 2 cm forward.
        self.add(self.hand((0, 0.2, 0)), self.samples.trigger("mouse6d", True))
        for k in range(1, 6):
            self.add(self.hand((0.01 * k, 0.2, 0.004 * k)))
        self.add(self.samples.trigger("mouse6d", False))
        self.assertPlayed(self.player, self.player.PlayAll())
        after = self.app.box_rep.GetBounds()
        shift = (0.05, 0.05, 0, 0, 0.02, 0.02)
        for k in range(6):
            self.assertAlmostEqual(after[k], before[k] + shift[k], delta=1e-9, msg="bounds %d" % k)
        self.assertEqual(self.picked, [])  # the widget's press, not a grab
        self.assertPropAt(self.app.cube, (0.2, 0, 0), 0)

    def test_the_laser_selects_and_drags_the_sphere(self):
        x, y = self.app.screen_pixel((-0.2, 0, 0.05))  # the sphere's front
        self.add(self.samples.screen("laser"), self.samples.cursor("laser", x, y))
        self.add(self.samples.trigger("laser", True))
        self.add(self.samples.cursor("laser", x, y - 64), self.samples.trigger("laser", False))
        self.assertPlayed(self.player, self.player.PlayUntil(2))
        self.assertIs(self.style.GetSceneView().GetHovered(), self.app.sphere)
        self.assertPlayed(self.player, self.player.PlayUntil(3))
        self.assertIs(self.style.GetSceneView().GetSelected(), self.app.sphere)
        self.assertEqual(self.picked, [self.app.sphere])
        self.assertPlayed(self.player, self.player.PlayAll())
        # 64 screen px up = 25 of the window's 300 px, in the view plane through the sphere's
        # centre (1.5 m from the camera, view angle 30 degrees).
        up = 25 * 2 * 1.5 * math.tan(math.radians(15)) / SIZE[1]
        self.assertPropAt(self.app.sphere, (-0.2, up, 0), 1e-9)

    def test_nothing_is_drawn_until_a_device_is_heard_from_then_the_image_changes(self):
        with tempfile.TemporaryDirectory() as tmp:
            plain = pathlib.Path(tmp) / "plain.png"
            self.style.Detach()
            self.app.window.Render()
            self.check.SetUpdateReferences(True)
            self.assertPassed(self.check.Screenshot(self.app.window, str(plain)))
            self.check.SetUpdateReferences(False)
            self.style = self.attach(self.app)
            self.style.SetPhysicalToWorldMatrix(vtk.vtkMatrix4x4())
            self.player.SetTracker(self.style)
            self.app.window.Render()
            self.assertScreenshot(self.app.window, plain, 0.0, 0.0)
            self.add(self.hand((0.2, 0.05, 0)), self.samples.trigger("mouse6d", True),
                     self.hand((0.26, 0.05, 0)), self.samples.trigger("mouse6d", False))
            self.assertPlayed(self.player, self.player.PlayAll())
            self.assertNotPassed(self.check.Screenshot(self.app.window, str(plain)))

    def test_screenshot_after_the_grab(self):
        self.style.SetStatusOverlayVisible(False)
        self.add(self.hand((0.2, 0.05, 0)), self.samples.trigger("mouse6d", True),
                 self.hand((0.26, 0.05, 0), (0, 0, 30)), self.samples.trigger("mouse6d", False),
                 self.hand((0.0, -0.08, 0)))
        self.assertPlayed(self.player, self.player.PlayAll())
        self.check.SetUpdateReferences(os.environ.get("VG_UPDATE_REFERENCES") == "1")
        self.check.SetActualImageDirectory(tempfile.gettempdir())
        self.assertScreenshot(self.app.window, REFERENCES / "python-grab.png")

    def test_bad_timeline_lines_are_refused_with_their_reason(self):
        self.assertFalse(self.player.AddJsonLine('{"topic": "pose6"'))
        self.assertIn("not a sample line", self.player.GetLastError())
        bad = self.samples.pose6("mouse6d", (0, 0, 0)).replace('"leds": 5', '"leds": -1')
        self.assertFalse(self.player.AddJsonLine(bad))
        self.assertIn("leds", self.player.GetLastError())
        self.assertFalse(self.player.AddWait(-1.0))
        self.assertFalse(self.player.LoadRecord("/nonexistent-dir/record.jsonl"))
        self.assertIn("/nonexistent-dir/record.jsonl", self.player.GetLastError())
        self.assertEqual(self.player.GetNumberOfSteps(), 0)
        with self.assertRaises(AssertionError) as failed:
            self.assertAdded(self.player, "{}")
        self.assertIn("not a sample line", str(failed.exception))

    def test_silence_makes_the_device_lost_in_replayed_time(self):
        self.add(self.hand((0.3, 0.3, 0)))
        self.assertTrue(self.player.AddWait(2.0))
        self.assertPlayed(self.player, self.player.PlayNext())
        self.assertEqual(self.style.GetRoleState("manipulate"), "tracking")
        self.assertPlayed(self.player, self.player.PlayNext())
        self.assertEqual(self.style.GetRoleState("manipulate"), "lost")
        self.assertAlmostEqual(self.player.GetReplayTime(), 2.0, delta=1e-9)


class InputSourcePush(unittest.TestCase):
    """Samples pushed without the player or DDS: the input source's plain-argument push."""

    def test_push_json_line(self):
        app = PlainApplication()
        style = vgvtk.vgInteractorStyleTracker()
        self.assertTrue(style.AttachTo(app.interactor, app.renderer))
        style.SetPhysicalToWorldMatrix(vtk.vtkMatrix4x4())
        source = style.GetInputSource()
        line = vgvtk_unittest.Samples().pose6("mouse6d", (0.1, 0.2, 0.3))
        self.assertTrue(source.PushJsonLine(line), source.GetLastError())
        self.assertEqual(style.ProcessInput(), 1)
        hand = style.GetManipulator().GetCursorActor().GetUserMatrix()
        self.assertEqual([hand.GetElement(i, 3) for i in range(3)], [0.1, 0.2, 0.3])
        self.assertFalse(source.PushJsonLine("[1, 2]"))
        self.assertIn("not a sample line", source.GetLastError())
        self.assertEqual(source.GetReceivedCount(), 1)
        style.Detach()


class OverDds(InProcess):
    """The same timelines over loopback DDS: the player publishes, the style's listener
    receives each sample before it is applied."""

    def attach(self, app):
        domain = os.environ.get("VG_TEST_DOMAIN")
        if domain is None:
            self.skipTest("VG_TEST_DOMAIN is not set (CTest sets it)")
        style = vgvtk.vgInteractorStyleTracker.Attach(app.interactor, app.renderer, None,
                                                      int(domain))
        self.assertIsNotNone(style)
        self.player.SetTransportToDds(int(domain))
        return style

    def tearDown(self):
        received = self.style.GetInputSource().GetReceivedCount()
        self.assertEqual(received, self.player.GetPlayedSamples())
        super().tearDown()


if __name__ == "__main__":
    unittest.main()
