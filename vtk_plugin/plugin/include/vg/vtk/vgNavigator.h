#pragma once
// Navigation with the 4-DOF (or 6-DOF) mouse. Fly: the hand's offset from a neutral
// position, minus a dead zone, times a gain, is the camera's velocity in its own axes (right,
// up, back), limited to a maximum speed; the 4-DOF roll turns the view. Grab the world: the
// scene follows the hand's motion (times the gain), speed-limited. Time comes from the
// samples' capture stamps, so a replayed record navigates exactly like the live session.
#include <array>
#include <cstdint>
#include <optional>

#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include "vg/scene/scene.hpp"

class vtkRenderer;

class vgNavigator : public vtkObject {
 public:
  static vgNavigator* New();
  vtkTypeMacro(vgNavigator, vtkObject)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Configure(const vg::scene::Navigation& navigation,
                 const vg::scene::TrackerToWorld& trackerToWorld);
  void SetRenderer(vtkRenderer* renderer);

  // One tracked hand sample (camera frame); returns true when the camera moved.
  bool Update(const std::array<double, 3>& positionCam, double rollDeg, std::int64_t stampNs);
  // Tracking lost: stop moving; the next sample starts afresh.
  void Suspend();

  // Degrees of roll ignored around zero, and the turn rate per degree of roll beyond it.
  static constexpr double kRollDeadZoneDeg = 5.0;

 protected:
  vgNavigator();
  ~vgNavigator() override;

 private:
  vgNavigator(const vgNavigator&) = delete;
  void operator=(const vgNavigator&) = delete;

  vg::scene::Navigation Navigation;
  vg::scene::TrackerToWorld TrackerToWorld;
  vtkSmartPointer<vtkRenderer> Renderer;
  std::optional<std::int64_t> LastStampNs;
  std::optional<std::array<double, 3>> LastHandWorld;
};
