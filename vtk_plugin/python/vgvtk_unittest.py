"""unittest helpers for interaction tests of a VTK application with the tracker attached.

The Python side of vg/vtk/vgInteractionGTest.h (docs/vtk.md, "Python"): assertions that fail
with what vgvtktesting's checks and player found, and the JSONL sample lines a
vgInteractionPlayer timeline is made of.

    class GrabTest(vgvtk_unittest.InteractionTestCase):
        def test_carry(self):
            samples = vgvtk_unittest.Samples()
            self.player.SetTracker(style)
            self.assertAdded(self.player, samples.pose6("mouse6d", (0.2, 0.05, 0)))
            self.assertPlayed(self.player, self.player.PlayAll())
            self.assertPropAt(cube, (0.26, 0, 0), 1e-6)
"""
import json
import math
import unittest

import vgvtktesting


class InteractionTestCase(unittest.TestCase):
    """A TestCase with a vgInteractionCheck (self.check) and a vgInteractionPlayer (self.player)
    made for each test, and assertions that report the check's detail or the player's error."""

    def setUp(self):
        super().setUp()
        self.check = vgvtktesting.vgInteractionCheck()
        self.player = vgvtktesting.vgInteractionPlayer()

    def tearDown(self):
        self.player.SetTracker(None)  # the tracker gets its steady clock back
        super().tearDown()

    def assertPassed(self, passed, msg=None):
        """passed: the result of one of self.check's checks; fails with its detail."""
        if not passed:
            self.fail(self._formatMessage(msg, self.check.GetDetail()))

    def assertNotPassed(self, passed, msg=None):
        """The check must fail (e.g. a screenshot that must differ); fails with its detail."""
        if passed:
            self.fail(self._formatMessage(msg, "passed: " + self.check.GetDetail()))

    def assertPropAt(self, prop, xyz, tolerance_m, msg=None):
        self.assertPassed(self.check.PropAt(prop, *xyz, tolerance_m), msg)

    def assertPropRotation(self, prop, rotation_deg, tolerance_deg, msg=None):
        self.assertPassed(self.check.PropRotation(prop, *rotation_deg, tolerance_deg), msg)

    def assertScreenshot(self, window, reference_png, max_mean_error=3.0,
                         max_bad_fraction=0.01, msg=None):
        self.assertPassed(self.check.Screenshot(window, str(reference_png), max_mean_error,
                                                max_bad_fraction), msg)

    def assertAdded(self, player, line, msg=None):
        """Adds one timeline line to player; fails with the reason it was refused."""
        if not player.AddJsonLine(line):
            self.fail(self._formatMessage(msg, "%s: %s" % (player.GetLastError(), line)))

    def assertPlayed(self, player, played, msg=None):
        """played: the result of PlayNext / PlayUntil / PlayAll; fails with the player's error."""
        if not played:
            self.fail(self._formatMessage(msg, "step %d of %d: %s" % (
                player.GetPlayedSteps(), player.GetNumberOfSteps(), player.GetLastError())))


def quaternion_wxyz(rotation_deg):
    """The unit quaternion of R = Rx(rx) Ry(ry) Rz(rz) (degrees, the record's euler_deg)."""
    q = (1.0, 0.0, 0.0, 0.0)
    for axis, angle in enumerate(rotation_deg):
        h = math.radians(angle) / 2.0
        r = [math.cos(h), 0.0, 0.0, 0.0]
        r[1 + axis] = math.sin(h)
        w1, x1, y1, z1 = q
        w2, x2, y2, z2 = r
        q = (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
             w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)
    return q


class Samples:
    """JSONL lines of the record format (docs/dds.md), one frame each, at rate_hz from start_ns.

    Positions are the tracker's (its camera frame, metres), which the style maps to the world
    by its physical-to-world matrix (default: the interaction's tracker_to_world)."""

    def __init__(self, rate_hz=60.0, start_ns=1_000_000_000):
        self.frame = 0
        self.period_ns = round(1e9 / rate_hz)
        self.start_ns = start_ns

    def _header(self, topic, device):
        self.frame += 1
        return {"topic": topic, "frame": self.frame,
                "stamp_ns": self.start_ns + (self.frame - 1) * self.period_ns, "device": device}

    def pose6(self, device, position_m, rotation_deg=(0.0, 0.0, 0.0)):
        s = self._header("pose6", device)
        s.update(state="tracking", position_m=list(position_m),
                 quaternion_wxyz=list(quaternion_wxyz(rotation_deg)),
                 euler_deg=list(rotation_deg), leds=5, reproj_px=0.1)
        return json.dumps(s)

    def lost(self, device):
        s = self._header("pose6", device)
        s.update(state="lost", leds=0)
        return json.dumps(s)

    def trigger(self, device, pressed):
        s = self._header("trigger", device)
        s["pressed"] = bool(pressed)
        return json.dumps(s)

    def cursor(self, device, x_px, y_px, screen_px=(1024, 768)):
        """The laser's cursor at pixel (x, y) of the screen (top-left origin)."""
        s = self._header("cursor", device)
        s.update(visible=True, screen_px=[x_px, y_px],
                 normalised=[x_px / screen_px[0], y_px / screen_px[1]])
        return json.dumps(s)

    def screen(self, device, screen_px=(1024, 768), camera_px=(640, 480)):
        """The laser tracker's screen calibration: the whole camera image is the screen."""
        s = self._header("screen", device)
        w, h = camera_px
        s.update(corners_px=[[0, 0], [w, 0], [w, h], [0, h]],
                 homography=[screen_px[0] / w, 0, 0, 0, screen_px[1] / h, 0, 0, 0, 1],
                 camera_size=list(camera_px), screen_size=list(screen_px))
        return json.dumps(s)
