"""A Python VTK application driven by a real vg-tracker process over DDS (docs/vtk.md, "Python").

The application: a cube actor, a trackball style, an off-screen window. vgvtk attaches the
tracker input to its interactor; vg-tracker runs the synthetic camera's scripted 6-DOF mouse
(mouse6d-lissajous: camera-frame centre (0, 0, 0.35) m, amplitudes 4 / 3 / 8 cm, trigger held
for frames 0-29 of every 120 at 60 fps) and publishes on loopback DDS. The interactor's own
event loop runs until the tracker has finished. Checks: samples received and accepted, the
hand's world path against the script, the grabbed cube following the hand rigidly, and
detach leaving the interactor, renderer and actor as before.

  tracker_test.py --tracker PATH [--domain N]
(CYCLONEDDS_URI: the loopback configuration; the domain defaults to VG_TEST_DOMAIN.)
"""
import argparse
import os
import subprocess
import sys
import time

import vtk
import vgvtk

# The scripted path in the VTK world (default tracker_to_world: world = Rz(180) p + (0, 0, -0.6)).
PATH_X, PATH_Y = 0.04, 0.03                 # |x|, |y| amplitudes, m
PATH_Z = (0.35 - 0.08 - 0.6, 0.35 + 0.08 - 0.6)  # world z bounds, m
FRAMES = 300                                 # 5 s at 60 fps
TOL = 0.005                                  # the tracker's error and filter overshoot, m


class Checks:
    def __init__(self):
        self.failures = []

    def __call__(self, ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            self.failures.append(what)


def matrix(m):
    return [m.GetElement(i, j) for i in range(4) for j in range(4)]


def translation(m):
    return (m.GetElement(0, 3), m.GetElement(1, 3), m.GetElement(2, 3))


def expected_grabbed(hand, hand_at_grab, actor_at_grab):
    """hand * inv(hand_at_grab) * actor_at_grab: the rigid grab of docs/vtk.md."""
    inv, step, out = vtk.vtkMatrix4x4(), vtk.vtkMatrix4x4(), vtk.vtkMatrix4x4()
    vtk.vtkMatrix4x4.Invert(hand_at_grab, inv)
    vtk.vtkMatrix4x4.Multiply4x4(hand, inv, step)
    vtk.vtkMatrix4x4.Multiply4x4(step, actor_at_grab, out)
    return out


def make_application():
    cube = vtk.vtkCubeSource()
    cube.SetXLength(0.4)
    cube.SetYLength(0.4)
    cube.SetZLength(0.4)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(cube.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.SetPosition(0.0, 0.0, -0.25)  # the whole scripted path is inside it
    renderer = vtk.vtkRenderer()
    renderer.AddActor(actor)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(320, 240)
    window.AddRenderer(renderer)
    interactor = vtk.vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    interactor.SetInteractorStyle(vtk.vtkInteractorStyleTrackballCamera())
    return actor, renderer, window, interactor


def observers(obj):
    """(event, command, priority, tag) of each observer, as vtkObject::PrintSelf lists them."""
    fields = [line.split(":", 1) for line in str(obj).splitlines()]
    fields = [(k.strip(), v.strip()) for k, v in (f for f in fields if len(f) == 2)]
    wanted = [v for k, v in fields if k in ("EventName", "Command", "Priority", "Tag")]
    return [tuple(wanted[i:i + 4]) for i in range(0, len(wanted), 4)]


def snapshot(interactor, renderer, actor):
    return {"observers": observers(interactor),
            "style": interactor.GetInteractorStyle(),
            "props": renderer.GetViewProps().GetNumberOfItems(),
            "property": actor.GetProperty(),
            "position": actor.GetPosition()}


class Recorder:
    """What the style and the interactor report while the tracker drives them."""

    def __init__(self, style, actor):
        self.style, self.actor = style, actor
        self.hand = style.GetManipulator().GetCursorActor()
        self.hands, self.states, self.grabs, self.moves = [], set(), 0, 0
        self.max_rigid_error = 0.0
        self.hand_at_grab, self.actor_at_grab = vtk.vtkMatrix4x4(), vtk.vtkMatrix4x4()
        style.AddObserver("StartInteractionEvent", self.on_start)
        style.AddObserver("InteractionEvent", self.on_move)

    def on_start(self, obj, event):
        self.grabs += 1
        self.hand_at_grab.DeepCopy(self.hand.GetUserMatrix())
        self.actor_at_grab.DeepCopy(self.actor.GetMatrix())

    def on_move(self, obj, event):
        self.moves += 1
        want = matrix(expected_grabbed(self.hand.GetUserMatrix(), self.hand_at_grab,
                                       self.actor_at_grab))
        got = matrix(self.actor.GetMatrix())
        self.max_rigid_error = max(self.max_rigid_error, max(abs(a - b) for a, b in zip(want, got)))

    def tick(self):
        self.states.add(self.style.GetRoleState("manipulate"))
        m = self.hand.GetUserMatrix()
        if self.hand.GetVisibility() and m is not None:
            p = translation(m)
            if not self.hands or p != self.hands[-1]:
                self.hands.append(p)


def run_tracker_session(args, interactor, recorder):
    tracker = subprocess.Popen(
        [args.tracker, "--mode", "mouse6d", "--domain", str(args.domain), "--source",
         "synthetic:mouse6d-lissajous?frames=%d" % FRAMES, "--quiet"])
    deadline = time.monotonic() + FRAMES / 60.0 + 30.0

    def on_timer(obj, event):
        recorder.tick()
        if tracker.poll() is not None or time.monotonic() > deadline:
            interactor.TerminateApp()

    tag = interactor.AddObserver("TimerEvent", on_timer)
    timer = interactor.CreateRepeatingTimer(20)
    interactor.Start()  # the interactor's own event loop: its timers drive the tracker input
    interactor.DestroyTimer(timer)
    interactor.RemoveObserver(tag)
    if tracker.poll() is None:
        tracker.kill()
    return tracker.wait()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--tracker", required=True)
    parser.add_argument("--domain", type=int, default=int(os.environ.get("VG_TEST_DOMAIN", "0")))
    args = parser.parse_args()
    check = Checks()

    actor, renderer, window, interactor = make_application()
    interactor.Initialize()
    window.Render()
    before = snapshot(interactor, renderer, actor)
    actor_before = vtk.vtkMatrix4x4()
    actor_before.DeepCopy(actor.GetMatrix())

    style = vgvtk.vgInteractorStyleTracker.Attach(interactor, renderer, None, args.domain)
    check(style is not None and style.IsAttached(), "Attach(interactor, renderer) on domain %d"
          % args.domain)
    if style is None:
        return 1
    recorder = Recorder(style, actor)
    attached = len(observers(interactor))
    check(attached > len(before["observers"]), "attached: %d observers on the interactor, %d before"
          % (attached, len(before["observers"])))
    code = run_tracker_session(args, interactor, recorder)
    check(code == 0, "vg-tracker exited %d" % code)

    source = style.GetInputSource()
    received, accepted = source.GetReceivedCount(), source.GetAcceptedCount()
    print("samples received %d, accepted %d, dropped %d; Move3DEvent %d, Select3DEvent %d"
          % (received, accepted, source.GetDroppedCount(), style.GetMove3DEventCount(),
             style.GetSelect3DEventCount()))
    check(accepted >= FRAMES // 3, "accepted >= %d samples" % (FRAMES // 3))
    # Poses that arrive between two input ticks are coalesced: one event per tick at most.
    moves = style.GetMove3DEventCount()
    check(20 <= moves <= accepted, "%d Move3DEvents (20 .. accepted)" % moves)
    check("tracking" in recorder.states, "role 'manipulate' was tracking (%s)"
          % sorted(recorder.states))

    xs, ys, zs = ([p[i] for p in recorder.hands] for i in range(3))
    check(len(recorder.hands) >= 20, "%d hand poses seen (>= 20)" % len(recorder.hands))
    if recorder.hands:
        span = (max(xs) - min(xs), max(ys) - min(ys), max(zs) - min(zs))
        print("hand x %.4f..%.4f y %.4f..%.4f z %.4f..%.4f m (span %.4f %.4f %.4f)"
              % (min(xs), max(xs), min(ys), max(ys), min(zs), max(zs), *span))
        inside = all(abs(x) <= PATH_X + TOL and abs(y) <= PATH_Y + TOL and
                     PATH_Z[0] - TOL <= z <= PATH_Z[1] + TOL for x, y, z in recorder.hands)
        check(inside, "every hand pose inside the scripted path's box")
        # 300 frames: 1.5 periods of x, one of y, half of z's (phase pi/3 .. 4 pi/3 through
        # pi/2: 0.08 + 0.08 sin(pi/3) = 0.149 m). A few poses lost on the way narrow a span.
        want = (2 * PATH_X, 2 * PATH_Y, 0.08 * (1 + 3 ** 0.5 / 2))
        for axis, got, full in zip("xyz", span, want):
            check(full - 0.015 <= got <= full + TOL, "%s span %.4f m, scripted %.4f"
                  % (axis, got, full))

    print("grabs %d, held-actor moves %d, largest rigid-grab error %.2e"
          % (recorder.grabs, recorder.moves, recorder.max_rigid_error))
    check(recorder.grabs >= 1, "the trigger grabbed the cube")
    check(recorder.moves >= 10, "the held cube moved with the hand")
    check(recorder.max_rigid_error < 1e-9, "the cube followed hand * inv(hand at grab) * cube")
    moved = [a - b for a, b in zip(translation(actor.GetMatrix()), translation(actor_before))]
    print("cube moved (%.4f, %.4f, %.4f) m" % tuple(moved))
    check(max(abs(d) for d in moved) >= 0.005, "the cube was left where the hand put it")

    actor_after = vtk.vtkMatrix4x4()
    actor_after.DeepCopy(actor.GetMatrix())
    style.Detach()
    window.Render()
    after = snapshot(interactor, renderer, actor)
    check(not style.IsAttached(), "detached")
    for key in before:
        value = after[key]
        shown = value.GetClassName() if hasattr(value, "GetClassName") else value
        shown = "%d of them" % len(value) if key == "observers" else shown
        check(value == before[key], "after detach, %s as before (%s)" % (key, shown))
    check(matrix(actor.GetMatrix()) == matrix(actor_after), "the moved cube stays where it is")
    print("python tracker test: %d failure(s)" % len(check.failures))
    return 1 if check.failures else 0


if __name__ == "__main__":
    sys.exit(main())
