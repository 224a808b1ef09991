// Laser picks against one mesh of 2k, 200k, 2M and 8M triangles (a sphere filling most of a
// 1024x768 view), through vgLaserSelector::PickAt: with the plugin's cell locators and, in the
// same run, without them (vtkCellPicker testing every cell: the picker before locators). Picks
// at 200 fixed pseudo-random display points, 150 in the view's centre (on the sphere) and 50
// anywhere (most beside it: a miss costs a full test too); without locators only the first
// 1e8 / triangles of them (at least 12) above 500k triangles, each such pick taking seconds. Both
// pickers must agree on every point tried. Prints the median and p99 per pick and the
// locator build time apart.
// Then grabs (vgManipulator::FindNearest, grab radius 0.03 m) at 200 fixed pseudo-random
// tips around the sphere (radius 0.3 m): half at 0.2-0.4 m from its centre in any direction
// (inside, on and off the surface), half towards the corners of its bounding box at 0.34-0.5 m
// (inside the box, off the sphere): through the cell locators already built, and in the same
// run the bounding-box grab (the reference: the nearest box within the radius). Prints the
// median and p99 per grab and what each grabbed.
// Usage (needs an X server): xvfb-run -a build/bench/vtk/vg_vtk_pick_bench [--sizes 2000,200000]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include "vg/vtk/vgLaserSelector.h"
#include "vg/vtk/vgManipulator.h"
#include "vg/vtk/vgPickLocators.h"
#include "vg/vtk/vgSceneView.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Row {
  double median_ms, p99_ms;
  int hits;
};

Row Time(vgLaserSelector* selector, const std::vector<std::array<double, 2>>& points) {
  std::vector<double> ms;
  int hits = 0;
  for (const auto& p : points) {
    const auto t0 = Clock::now();
    hits += selector->PickAt(p[0], p[1]) != nullptr;
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms[std::min(ms.size() - 1, ms.size() * 99 / 100)], hits};
}

// The bounding-box grab, the reference: the nearest box within `radius` (0 inside).
vtkActor* NearestBounds(vgSceneView* view, const double p[3], double radius) {
  vtkActor* best = nullptr;
  double bestD = radius;
  for (vtkActor* a : view->GetPickableActors()) {
    const double* b = a->GetBounds();
    double d2 = 0;
    for (int i = 0; i < 3; ++i) {
      const double out = std::max({b[2 * i] - p[i], p[i] - b[2 * i + 1], 0.0});
      d2 += out * out;
    }
    if (std::sqrt(d2) <= bestD) {
      bestD = std::sqrt(d2);
      best = a;
    }
  }
  return best;
}

template <class F>
Row TimeGrabs(F grab, const std::vector<std::array<double, 3>>& tips) {
  std::vector<double> ms;
  int hits = 0;
  for (const auto& p : tips) {
    const auto t0 = Clock::now();
    hits += grab(p.data()) != nullptr;
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms[std::min(ms.size() - 1, ms.size() * 99 / 100)], hits};
}

void BenchGrabs(vgSceneView* view, vgPickLocators* locators,
                const std::vector<std::array<double, 3>>& tips) {
  vtkNew<vgManipulator> manipulator;
  manipulator->SetSceneView(view);
  manipulator->SetPickLocators(locators);
  manipulator->SetGrabRadius(0.03);
  const Row box = TimeGrabs([&](const double* p) { return NearestBounds(view, p, 0.03); }, tips);
  const Row geo = TimeGrabs([&](const double* p) { return manipulator->FindNearest(p); }, tips);
  int expected = 0;  // what the geometry should grab: within 0.03 m of the sphere or inside
  for (const auto& p : tips) expected += std::hypot(p[0], p[1], p[2]) <= 0.33;
  std::printf(
      "          grab  bounding box: median %7.4f ms  p99 %7.4f ms, grabs %3d | geometry: "
      "median %7.4f ms  p99 %7.4f ms, grabs %3d (%d tips within 0.03 m of the sphere or "
      "inside it)\n",
      box.median_ms, box.p99_ms, box.hits, geo.median_ms, geo.p99_ms, geo.hits, expected);
}

void Bench(long cells, const std::vector<std::array<double, 2>>& points,
           const std::vector<std::array<double, 3>>& tips) {
  // A UV sphere of theta x phi resolution has about 2 * theta * phi triangles.
  const int res = std::max(8, static_cast<int>(std::lround(std::sqrt(cells / 2.0))));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(res);
  sphere->SetPhiResolution(res);
  sphere->SetRadius(0.3);
  sphere->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(1024, 768);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();
  vtkNew<vgSceneView> view;
  view->Adopt(renderer);

  vtkNew<vgLaserSelector> plain;  // every cell tested
  plain->GetPickLocators()->SetMinimumCells(VTK_ID_MAX);
  plain->SetSceneView(view);
  plain->AddToRenderer(renderer);
  vtkNew<vgLaserSelector> located;
  const auto t0 = Clock::now();
  located->SetSceneView(view);
  const double build_s = std::chrono::duration<double>(Clock::now() - t0).count();
  located->AddToRenderer(renderer);

  const long triangles = sphere->GetOutput()->GetNumberOfCells();
  const std::size_t slow = std::clamp<std::size_t>(
      static_cast<std::size_t>(1e8 / static_cast<double>(triangles)), 12, points.size());
  const Row a = Time(plain, {points.begin(), points.begin() + static_cast<long>(slow)});
  const Row b_same = Time(located, {points.begin(), points.begin() + static_cast<long>(slow)});
  const Row b = Time(located, points);
  std::printf(
      "%9ld triangles  without locator: median %8.3f ms  p99 %8.3f ms | with locator: "
      "median %7.4f ms  p99 %7.4f ms (built once in %.3f s) | %4.0fx | hits %d / %d\n",
      triangles, a.median_ms, a.p99_ms, b.median_ms, b.p99_ms, build_s,
      a.median_ms / b_same.median_ms, b.hits, static_cast<int>(points.size()));
  std::printf(
      "          (without locator: %zu picks, %d hits; with locator on the same points: %d "
      "hits)\n",
      slow, a.hits, b_same.hits);
  if (a.hits != b_same.hits) std::printf("  MISMATCH: the two pickers disagree\n");
  BenchGrabs(view, located->GetPickLocators(), tips);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<long> sizes{2000, 200000, 2000000, 8000000};
  if (argc == 3 && std::string(argv[1]) == "--sizes") {
    sizes.clear();
    std::stringstream list(argv[2]);
    for (std::string item; std::getline(list, item, ',');) sizes.push_back(std::stol(item));
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> cx(362, 662), cy(234, 534), x(0, 1024), y(0, 768);
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i < 200; ++i) {
    points.push_back(i % 4 == 3 ? std::array<double, 2>{x(rng), y(rng)}
                                : std::array<double, 2>{cx(rng), cy(rng)});
  }
  std::uniform_real_distribution<double> unit(-1, 1), near(0.2, 0.4), corner(0.34, 0.5);
  std::vector<std::array<double, 3>> tips;
  for (int i = 0; i < 200; ++i) {
    std::array<double, 3> d{unit(rng), unit(rng), unit(rng)};
    if (i % 2 == 1) {
      for (double& c : d) c = (c < 0 ? -1.0 : 1.0) * (0.8 + 0.2 * std::abs(c));
    }
    const double n = std::hypot(d[0], d[1], d[2]);
    const double r = i % 2 == 0 ? near(rng) : corner(rng);
    tips.push_back({d[0] / n * r, d[1] / n * r, d[2] / n * r});
  }
  for (long n : sizes) Bench(n, points, tips);
  return 0;
}
