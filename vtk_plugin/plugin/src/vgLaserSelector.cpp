#include "vg/vtk/vgLaserSelector.h"

#include <cmath>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkCoordinate.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "vg/input/dwell_detector.hpp"
#include "vg/vtk/vgSceneView.h"

vtkStandardNewMacro(vgLaserSelector)

namespace {

vtkSmartPointer<vtkPolyData> Polygon(std::initializer_list<std::array<double, 2>> corners,
                                     bool lines) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (const auto& c : corners) points->InsertNextPoint(c[0], c[1], 0);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  if (lines) {
    for (vtkIdType i = 0; i + 1 < points->GetNumberOfPoints(); i += 2) {
      const vtkIdType ids[2] = {i, i + 1};
      cells->InsertNextCell(2, ids);
    }
    data->SetLines(cells);
  } else {
    std::vector<vtkIdType> ids;
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) ids.push_back(i);
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    data->SetPolys(cells);
  }
  return data;
}

}  // namespace

vgLaserSelector::vgLaserSelector() : Dwell(std::make_unique<vg::input::DwellDetector>(1.0, 12.0)) {
  this->Picker->PickFromListOn();
  this->Picker->SetTolerance(0.001);
  // The white calibration image: a quad covering the screen's region of the viewport
  // (Configure; the whole viewport until then).
  vtkNew<vtkPolyDataMapper2D> white;
  white->SetInputData(Polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, false));
  vtkNew<vtkCoordinate> normalised;
  normalised->SetCoordinateSystemToNormalizedViewport();
  white->SetTransformCoordinate(normalised);
  this->CalibrationImage->SetMapper(white);
  this->CalibrationImage->GetProperty()->SetColor(1, 1, 1);
  this->CalibrationImage->VisibilityOff();
  this->CalibrationImage->SetPickable(false);
  // The cursor marker: a cross of 2 x 20 display pixels, moved by SetPosition.
  vtkNew<vtkPolyDataMapper2D> cross;
  cross->SetInputData(Polygon({{-10, 0}, {10, 0}, {0, -10}, {0, 10}}, true));
  this->Marker->SetMapper(cross);
  // Positions in the window's display coordinates (ToDisplay), not the renderer's viewport.
  this->Marker->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  this->Marker->GetProperty()->SetColor(1, 0.2, 0.1);
  this->Marker->GetProperty()->SetLineWidth(2);
  this->Marker->VisibilityOff();
  this->Marker->SetPickable(false);
}

vgLaserSelector::~vgLaserSelector() = default;

void vgLaserSelector::Configure(const vg::scene::Laser& laser,
                                const vg::scene::WorkbenchScreen& screen) {
  this->Laser = laser;
  this->ScreenWidthPx = screen.width_px;
  this->ScreenHeightPx = screen.height_px;
  // The calibration image covers the screen's region of the viewport, nothing else.
  const auto& r = laser.region;
  vtkPolyDataMapper2D::SafeDownCast(this->CalibrationImage->GetMapper())
      ->SetInputData(Polygon({{r[0], r[1]}, {r[2], r[1]}, {r[2], r[3]}, {r[0], r[3]}}, false));
  this->Dwell = std::make_unique<vg::input::DwellDetector>(laser.dwell_s, laser.dwell_radius_px);
  this->UpdateCalibrationImage();
}

void vgLaserSelector::UpdateCalibrationImage() {
  const bool wanted = this->BeforeContact || this->DeviceSeen;
  this->CalibrationImage->SetVisibility(this->Laser.white_calibration && !this->Calibrated &&
                                        wanted);
}

void vgLaserSelector::SetCalibrationBeforeContact(bool before) {
  this->BeforeContact = before;
  this->UpdateCalibrationImage();
}

void vgLaserSelector::OnDeviceSeen() {
  if (this->DeviceSeen) return;
  this->DeviceSeen = true;
  this->UpdateCalibrationImage();
}

void vgLaserSelector::SetSceneView(vgSceneView* view) {
  this->View = view;
  this->RefreshPickList();
}

void vgLaserSelector::RefreshPickList() {
  this->Picker->InitializePickList();
  const auto actors = this->View ? this->View->GetPickableActors() : std::vector<vtkActor*>{};
  for (vtkActor* a : actors) this->Picker->AddPickList(a);
  this->Locators->Track(this->Picker, actors);
}

void vgLaserSelector::AddToRenderer(vtkRenderer* renderer) {
  this->Renderer = renderer;
  renderer->AddActor2D(this->Marker);
  renderer->AddActor2D(this->CalibrationImage);
}

void vgLaserSelector::RemoveFromRenderer() {
  if (!this->Renderer) return;
  this->Renderer->RemoveActor2D(this->Marker);
  this->Renderer->RemoveActor2D(this->CalibrationImage);
  this->Renderer = nullptr;
}

bool vgLaserSelector::IsCalibrationImageShown() const {
  return this->CalibrationImage->GetVisibility() != 0;
}

void vgLaserSelector::OnScreenCalibration(int widthPx, int heightPx) {
  if (widthPx > 0 && heightPx > 0) {
    this->ScreenWidthPx = widthPx;
    this->ScreenHeightPx = heightPx;
  }
  this->Calibrated = true;
  this->CalibrationImage->VisibilityOff();
}

std::array<double, 2> vgLaserSelector::ToDisplay(double xPx, double yPx) const {
  double w = this->ScreenWidthPx, h = this->ScreenHeightPx;
  double viewport[4] = {0, 0, 1, 1};
  if (this->Renderer && this->Renderer->GetRenderWindow()) {
    const int* size = this->Renderer->GetRenderWindow()->GetSize();
    w = size[0];
    h = size[1];
    this->Renderer->GetViewport(viewport);
  }
  // Screen pixels have their origin at the top-left corner (docs/design.md 4); VTK's display
  // coordinates at the bottom-left. The screen covers Laser.region of the renderer's viewport.
  const auto& r = this->Laser.region;
  const double u = r[0] + xPx / this->ScreenWidthPx * (r[2] - r[0]);
  const double v = r[1] + (1.0 - yPx / this->ScreenHeightPx) * (r[3] - r[1]);
  return {(viewport[0] + u * (viewport[2] - viewport[0])) * w,
          (viewport[1] + v * (viewport[3] - viewport[1])) * h};
}

vtkActor* vgLaserSelector::PickAt(double x, double y) {
  if (!this->Renderer || !this->View) return nullptr;
  this->Locators->Refresh();
  if (!this->Picker->Pick(x, y, 0, this->Renderer)) return nullptr;
  vtkActor* actor = this->Picker->GetActor();
  return this->View->IsPickable(actor) ? actor : nullptr;
}

void vgLaserSelector::Click() {
  ++this->Clicks;
  if (this->View) this->View->SetSelected(this->View->GetHovered());
}

void vgLaserSelector::DragTo(double x, double y) {
  vtkActor* target = this->View ? this->View->GetSelected() : nullptr;
  if (!target || !this->Renderer) return;
  this->Renderer->SetDisplayPoint(x, y, this->DragDepth);
  this->Renderer->DisplayToWorld();
  double world[4];
  this->Renderer->GetWorldPoint(world);
  if (world[3] == 0) return;
  // The object's centre goes to the point under the cursor plus the offset it had there.
  const double* centre = target->GetCenter();
  vtkNew<vtkMatrix4x4> motion;
  if (!this->View->GetMotion(target, motion)) return;
  for (int i = 0; i < 3; ++i) {
    const double to = world[i] / world[3] + this->DragOffset[i];
    motion->SetElement(i, 3, motion->GetElement(i, 3) + to - centre[i]);
  }
  this->View->SetMotion(target, motion);
  this->View->SyncLabels();
}

bool vgLaserSelector::OnCursor(bool visible, double xPx, double yPx, std::int64_t stampNs) {
  if (!visible) {
    this->Display.reset();
    this->Dwell->reset();
    this->Marker->VisibilityOff();
    if (this->View && !this->DragArmed) this->View->SetHovered(nullptr);
    return true;
  }
  const auto d = this->ToDisplay(xPx, yPx);
  this->Display = d;
  this->CursorPx = {xPx, yPx};
  this->Marker->SetPosition(d[0], d[1]);
  this->Marker->VisibilityOn();
  // A press drags its selection once the cursor has left the dwell radius around where it was
  // pressed, so the spot's jitter between a click's press and release moves nothing.
  if (this->DragArmed && !this->Dragging &&
      std::hypot(xPx - this->PressPx[0], yPx - this->PressPx[1]) > this->Laser.dwell_radius_px) {
    this->Dragging = true;
  }
  if (this->Dragging) {
    this->DragTo(d[0], d[1]);
    return true;
  }
  if (this->DragArmed) return true;
  if (this->View) this->View->SetHovered(this->PickAt(d[0], d[1]));
  if (this->Dwell->update(xPx, yPx, stampNs) && this->View && this->View->GetHovered()) {
    this->Click();
  }
  return true;
}

bool vgLaserSelector::OnTrigger(bool pressed) {
  if (pressed == this->Pressed) return false;
  this->Pressed = pressed;
  if (!pressed) {
    this->DragArmed = false;
    this->Dragging = false;
    return true;
  }
  this->Click();
  vtkActor* target = this->View ? this->View->GetSelected() : nullptr;
  if (target && this->Display && this->Renderer) {
    // Keep the object's depth and its offset from the point under the cursor.
    const double* centre = target->GetCenter();
    this->Renderer->SetWorldPoint(centre[0], centre[1], centre[2], 1.0);
    this->Renderer->WorldToDisplay();
    double display[3];
    this->Renderer->GetDisplayPoint(display);
    this->DragDepth = display[2];
    this->Renderer->SetDisplayPoint((*this->Display)[0], (*this->Display)[1], this->DragDepth);
    this->Renderer->DisplayToWorld();
    double world[4];
    this->Renderer->GetWorldPoint(world);
    for (int i = 0; i < 3; ++i) this->DragOffset[i] = centre[i] - world[i] / world[3];
    this->DragArmed = true;
    this->PressPx = this->CursorPx;
  }
  return true;
}

void vgLaserSelector::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Calibrated: " << this->Calibrated << "\n";
  os << indent << "Clicks: " << this->Clicks << " Pressed on a selection: " << this->DragArmed
     << " Dragging: " << this->Dragging << "\n";
  os << indent << "Screen: " << this->ScreenWidthPx << "x" << this->ScreenHeightPx << "\n";
}
