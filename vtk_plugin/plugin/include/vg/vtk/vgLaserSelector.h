#pragma once
// Laser selection on the projected (workbench) screen: the cursor's screen pixel maps to the
// display coordinates of the window that shows the screen; the object under it (picked at
// display coordinates) is hovered; a trigger edge or a dwell selects it; holding the trigger
// drags the selection in the view plane. Until a screen calibration arrives a white image
// covers the view, so the tracker can find the screen's corners: from the start, or (in an
// application the plugin is attached to) only once the laser device has been heard from.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include "vg/scene/scene.hpp"
#include "vg/vtk/vgPickLocators.h"

class vtkActor;
class vtkActor2D;
class vtkCellPicker;
class vtkRenderer;
class vgSceneView;
#ifndef __VTK_WRAP__  // VTK 9.1's wrapper parser does not read C++17 nested namespaces
namespace vg::input {
class DwellDetector;
}
#endif

class vgLaserSelector : public vtkObject {
 public:
  static vgLaserSelector* New();
  vtkTypeMacro(vgLaserSelector, vtkObject)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Configure(const vg::scene::Laser& laser, const vg::scene::WorkbenchScreen& screen);
  void SetSceneView(vgSceneView* view);
  void AddToRenderer(vtkRenderer* renderer);  // calibration image and cursor marker
  void RemoveFromRenderer();
  // Re-reads the scene view's pickable actors (after vgSceneView::Sync changed them).
  void RefreshPickList();

  // A cursor sample (screen pixels, top-left origin). Returns true when the scene changed.
  bool OnCursor(bool visible, double xPx, double yPx, std::int64_t stampNs);
  bool OnTrigger(bool pressed);
  void OnScreenCalibration(int widthPx, int heightPx);
  // true (default): the calibration image shows from the start; false: only once OnDeviceSeen
  // was called (a sample of the laser device arrived) and no calibration yet.
  void SetCalibrationBeforeContact(bool before);
  void OnDeviceSeen();
  bool IsCalibrated() const { return this->Calibrated; }
  bool IsCalibrationImageShown() const;

  // Screen pixels -> display coordinates of the renderer's window (bottom-left origin).
  std::array<double, 2> ToDisplay(double xPx, double yPx) const;
  int GetClickCount() const { return this->Clicks; }
  bool IsDragging() const { return this->Dragging; }
  // The pickable object whose geometry is under display coordinates (x, y), or nullptr.
  vtkActor* PickAt(double displayX, double displayY);
  // The picker's cell locators (one per pickable mesh of at least GetMinimumCells() cells).
  vgPickLocators* GetPickLocators() const { return this->Locators; }

 protected:
  vgLaserSelector();
  ~vgLaserSelector() override;

 private:
  vgLaserSelector(const vgLaserSelector&) = delete;
  void operator=(const vgLaserSelector&) = delete;
  void Click();
  void DragTo(double displayX, double displayY);
  void UpdateCalibrationImage();

  vg::scene::Laser Laser;
  int ScreenWidthPx{1024};
  int ScreenHeightPx{768};
  vtkSmartPointer<vgSceneView> View;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkNew<vtkCellPicker> Picker;
  vtkNew<vgPickLocators> Locators;
  vtkNew<vtkActor2D> CalibrationImage;
  vtkNew<vtkActor2D> Marker;
  std::unique_ptr<vg::input::DwellDetector> Dwell;
  std::optional<std::array<double, 2>> Display;  // last cursor, display coordinates
  bool Calibrated{false};
  bool BeforeContact{true};
  bool DeviceSeen{false};
  bool Pressed{false};
  bool DragArmed{false};  // pressed on a selection: a drag once the cursor leaves the radius
  bool Dragging{false};
  std::array<double, 2> CursorPx{0, 0};  // last visible cursor, screen px
  std::array<double, 2> PressPx{0, 0};   // the cursor at the press
  double DragDepth{0};                   // display z of the dragged object
  double DragOffset[3]{0, 0, 0};
  int Clicks{0};
};
