#pragma once
// A plain VTK application as a new user writes one (trackball style, a vtkBoxWidget2, two
// actors sharing one vtkProperty, an actor with a Position and a UserMatrix of its own), and
// a feeder that plays a tracker's samples into the attached tracker style through its
// in-process input source (no DDS).
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include <vtkActor.h>
#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>

#include "vg/vtk/vgInteractorStyleTracker.h"
#include "vg/vtk/vgTrackerInputSource.h"

namespace vg::test {

using Vec3 = std::array<double, 3>;

inline Vec3 Translation(vtkMatrix4x4* m) {
  return {m->GetElement(0, 3), m->GetElement(1, 3), m->GetElement(2, 3)};
}

struct App {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> trackball;
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkPolyDataMapper> cubeMapper;
  vtkNew<vtkProperty> shared;
  vtkNew<vtkActor> left;    // Position (-0.2, 0, 0), the shared property, inside the box widget
  vtkNew<vtkActor> right;   // Position (0.2, 0, 0), the shared property
  vtkNew<vtkActor> placed;  // Position (0, 0.25, 0) and its own UserMatrix
  vtkNew<vtkMatrix4x4> placedMatrix;
  vtkNew<vtkBoxWidget2> box;
  vtkNew<vtkBoxRepresentation> boxRep;
  vtkSmartPointer<vgInteractorStyleTracker> tracker;

  App() {
    window->SetOffScreenRendering(1);
    window->SetSize(400, 300);
    window->AddRenderer(renderer);
    interactor->SetRenderWindow(window);
    interactor->SetInteractorStyle(trackball);
    cube->SetXLength(0.1);
    cube->SetYLength(0.1);
    cube->SetZLength(0.1);
    cubeMapper->SetInputConnection(cube->GetOutputPort());
    shared->SetColor(0.8, 0.2, 0.2);
    shared->SetAmbient(0.3);
    for (vtkActor* a : {left.Get(), right.Get(), placed.Get()}) {
      a->SetMapper(cubeMapper);
      renderer->AddActor(a);
    }
    left->SetProperty(shared);
    right->SetProperty(shared);
    left->SetPosition(-0.2, 0, 0);
    right->SetPosition(0.2, 0, 0);
    placed->SetPosition(0, 0.25, 0);
    placed->GetProperty()->SetColor(0.2, 0.6, 0.9);
    vtkNew<vtkTransform> t;
    t->Translate(0, 0, -0.05);
    t->RotateZ(30);
    placedMatrix->DeepCopy(t->GetMatrix());
    placed->SetUserMatrix(placedMatrix);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 1.5);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    renderer->ResetCameraClippingRange();
    box->SetInteractor(interactor);
    box->SetRepresentation(boxRep);
    boxRep->SetPlaceFactor(1.0);
    double bounds[6] = {-0.3, -0.1, -0.1, 0.1, -0.1, 0.1};
    boxRep->PlaceWidget(bounds);
    box->On();
    window->Render();
  }
  ~App() { this->Detach(); }

  // Attached through the in-process input source (AttachTo; vgAttachTrackerStyle does the
  // same after starting DDS).
  vgInteractorStyleTracker* Attach() {
    tracker = vtkSmartPointer<vgInteractorStyleTracker>::New();
    if (!tracker->AttachTo(interactor, renderer)) return nullptr;
    return tracker;
  }
  void Detach() {
    if (tracker) tracker->Detach();
  }
  void BoxBounds(double b[6]) {
    const double* x = boxRep->GetBounds();
    for (int i = 0; i < 6; ++i) b[i] = x[i];
  }
};

// The observers an object has, as VTK prints them ("vtkObserver ... Event: ... Command: ...").
inline std::string Observers(vtkObject* o) {
  std::ostringstream all;
  o->Print(all);
  std::istringstream lines(all.str());
  std::string line;
  std::string out;
  while (std::getline(lines, line)) {
    if (line.find("Event:") != std::string::npos || line.find("Command:") != std::string::npos ||
        line.find("Priority:") != std::string::npos)
      out += line + "\n";
  }
  return out;
}

inline std::string Printed(vtkObject* o) {
  std::ostringstream s;
  o->Print(s);
  return s.str();
}

inline double Distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

// Samples as the default roles' trackers publish them, applied at once (ProcessInput).
class Feeder {
 public:
  explicit Feeder(vgInteractorStyleTracker* style) : style_(style) {}

  // The 6-DOF mouse at world point `w` (the default tracker-to-world: p_cam = Rz(180) (w - t),
  // t = (0, 0, -0.6)), its orientation the identity in the camera frame.
  void Hand(const Vec3& w) { Push(PoseAt(w)); }
  void Physical(const Vec3& p) { Push(PhysicalPose(p)); }
  vg::record::Pose6Sample PoseAt(const Vec3& w) { return PhysicalPose({-w[0], -w[1], w[2] + 0.6}); }
  vg::record::Pose6Sample PhysicalPose(const Vec3& p) {
    vg::record::Pose6Sample s;
    s.header = Header("mouse6d");
    s.state = vg::record::TrackingState::Tracking;
    s.position_m = p;
    s.quaternion_wxyz = std::array<double, 4>{1, 0, 0, 0};
    s.euler_deg = std::array<double, 3>{0, 0, 0};
    s.leds = 5;
    s.reproj_px = 0.1;
    return s;
  }
  void Trigger(bool pressed, const std::string& device = "mouse6d") {
    vg::record::TriggerSample t;
    t.header = Header(device);
    t.pressed = pressed;
    Push(t);
  }
  // The laser's cursor at screen pixel (x, y) of the default 1024 x 768 screen.
  void Cursor(double x, double y) {
    vg::record::CursorSample c;
    c.header = Header("laser");
    c.visible = true;
    c.screen_px = std::array<double, 2>{x, y};
    c.normalised = std::array<double, 2>{x / 1024, y / 768};
    Push(c);
  }
  // A 6-DOF pose of `device` at world point `w` (e.g. a tracked head).
  void PoseOf(const std::string& device, const Vec3& w) {
    auto s = PoseAt(w);
    s.header.device = device;
    Push(s);
  }
  void Status(const std::string& device) {
    vg::record::StatusSample s;
    s.header = Header(device);
    s.state = vg::record::TrackingState::Initialising;
    s.message = "calibrating the screen";
    Push(s);
  }
  void Screen(const std::string& device) {
    vg::record::ScreenSample s;
    s.header = Header(device);
    s.homography = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    s.camera_width = 640;
    s.camera_height = 480;
    Push(s);
  }
  void Push(const vg::record::Sample& s) {
    style_->GetInputSource()->Push(s);
    style_->ProcessInput();
  }

 private:
  vg::record::SampleHeader Header(const std::string& device) {
    vg::record::SampleHeader h;
    h.device = device;
    h.frame = ++frame_;
    h.capture_ns = frame_ * 16'666'667;
    return h;
  }
  vgInteractorStyleTracker* style_;
  std::int64_t frame_{0};
};

}  // namespace vg::test
