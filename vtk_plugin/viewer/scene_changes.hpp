#pragma once
// What the devices did to a scene during a viewer run, for its final report: which pickable
// objects moved (centre of their bounds, start to end) and what is selected or held at the end.
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <vtkActor.h>

#include "vg/vtk/vgSceneView.h"

class SceneChanges {
 public:
  explicit SceneChanges(vgSceneView* view) : view_(view) {
    for (vtkActor* actor : view->GetPickableActors()) start_.emplace_back(actor, Centre(actor));
  }

  // "objects moved: blue-sphere 4.1 cm; selected: none; held: none" (moves under 1 mm are
  // not counted).
  std::string Report() const {
    std::string moved;
    for (const auto& [actor, from] : start_) {
      const Point to = Centre(actor);
      const double d =
          std::sqrt((to.x - from.x) * (to.x - from.x) + (to.y - from.y) * (to.y - from.y) +
                    (to.z - from.z) * (to.z - from.z));
      if (d < 1e-3) continue;
      char buf[32];
      std::snprintf(buf, sizeof buf, " %.1f cm", 100.0 * d);
      moved += (moved.empty() ? "" : ", ") + view_->NameOf(actor) + buf;
    }
    return "objects moved: " + (moved.empty() ? std::string("none") : moved) +
           "; selected: " + NameOr(view_->GetSelected()) + "; held: " + NameOr(view_->GetGrabbed());
  }

 private:
  struct Point {
    double x, y, z;
  };
  static Point Centre(vtkActor* actor) {
    const double* c = actor->GetCenter();  // of the bounds, the user matrix included
    return {c[0], c[1], c[2]};
  }
  std::string NameOr(vtkActor* actor) const {
    return actor == nullptr ? "none" : view_->NameOf(actor);
  }

  vgSceneView* view_;
  std::vector<std::pair<vtkActor*, Point>> start_;
};
