#include "vg/vtk/vgPickLocators.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <vtkActor.h>
#include <vtkCell.h>
#include <vtkCellPicker.h>
#include <vtkDataSet.h>
#include <vtkGenericCell.h>
#include <vtkMapper.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkStaticCellLocator.h>

vtkStandardNewMacro(vgPickLocators);

vgPickLocators::vgPickLocators() : Cell(vtkSmartPointer<vtkGenericCell>::New()) {}
vgPickLocators::~vgPickLocators() = default;

void vgPickLocators::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Locators: " << this->Entries.size() << " (" << this->GetNumberOfLocators()
     << " for the picker; built " << this->Builds << " times, " << this->BuildSeconds << " s)\n";
}

std::size_t vgPickLocators::GetNumberOfLocators() const {
  return static_cast<std::size_t>(std::count_if(this->Entries.begin(), this->Entries.end(),
                                                [](const Entry& e) { return e.ForPicker; }));
}

void vgPickLocators::Build(Entry& entry) {
  const auto t0 = std::chrono::steady_clock::now();
  entry.Locator->SetDataSet(entry.Mesh);
  entry.Locator->BuildLocator();
  entry.BuiltFor = entry.Mesh->GetMTime();
  ++this->Builds;
  this->BuildSeconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void vgPickLocators::Track(vtkCellPicker* picker, const std::vector<vtkActor*>& actors) {
  if (this->Picker) this->Picker->RemoveAllLocators();
  this->Picker = picker;
  std::vector<Entry> kept;
  for (vtkActor* actor : actors) {
    vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
    vtkDataSet* mesh = mapper ? mapper->GetInput() : nullptr;
    if (!mesh) continue;
    const auto same = [mesh](const Entry& e) { return e.Mesh == mesh; };
    if (std::any_of(kept.begin(), kept.end(), same)) continue;  // actors sharing one mesh
    auto old = std::find_if(this->Entries.begin(), this->Entries.end(), same);
    if (old != this->Entries.end()) {
      kept.push_back(*old);
    } else {
      kept.push_back({mesh, vtkSmartPointer<vtkStaticCellLocator>::New(), 0, false});
    }
    Entry& e = kept.back();
    e.ForPicker = mesh->GetNumberOfCells() >= this->MinimumCells;
    if (e.ForPicker && e.BuiltFor == 0) this->Build(e);
  }
  this->Entries = std::move(kept);
  if (picker) {
    for (const Entry& e : this->Entries) {
      if (e.ForPicker) picker->AddLocator(e.Locator);
    }
  }
}

void vgPickLocators::Refresh() {
  for (Entry& e : this->Entries) {
    if (e.ForPicker && e.Mesh->GetMTime() != e.BuiltFor) this->Build(e);
  }
}

vgPickLocators::Entry& vgPickLocators::EntryFor(vtkDataSet* mesh) {
  auto it = std::find_if(this->Entries.begin(), this->Entries.end(),
                         [mesh](const Entry& e) { return e.Mesh == mesh; });
  if (it == this->Entries.end()) {
    this->Entries.push_back({mesh, vtkSmartPointer<vtkStaticCellLocator>::New(), 0, false});
    it = this->Entries.end() - 1;
  }
  if (it->Mesh->GetMTime() != it->BuiltFor) this->Build(*it);
  return *it;
}

// Crossings of the segment from `from` to `to` with the mesh's cells, first to last through
// the locator (each walk stops at the first cell hit; the next starts just past it, so a
// crossing on an edge shared by two cells counts once).
int vgPickLocators::Crossings(Entry& entry, const double from[3], const double to[3]) {
  double a[3] = {from[0], from[1], from[2]};
  const double length = std::sqrt(vtkMath::Distance2BetweenPoints(from, to));
  const double step = 1e-9 * length;
  int n = 0;
  for (; n < 10000; ++n) {
    double t = 0, x[3], pcoords[3];
    int subId = 0;
    vtkIdType cellId = -1;
    if (!entry.Locator->IntersectWithLine(a, to, 0.0, t, x, pcoords, subId, cellId, this->Cell)) {
      break;
    }
    const double left = std::sqrt(vtkMath::Distance2BetweenPoints(x, to));
    if (left <= step) break;
    for (int i = 0; i < 3; ++i) a[i] = x[i] + (to[i] - x[i]) * step / left;
  }
  return n + (n == 10000 ? 1 : 0);  // a mesh crossed that often is not taken as closed
}

// A closed surface has an odd number of crossings on either side of a point inside it along
// any line; an open one (a plane, a bowl) differs between the two sides. The line's direction
// is along no axis, so that it does not run along the edges of axis-aligned meshes.
bool vgPickLocators::InsideClosed(Entry& entry, const double p[3]) {
  const double* b = entry.Mesh->GetBounds();
  const double reach = 2.0 * std::hypot(b[1] - b[0], b[3] - b[2], b[5] - b[4]) + 1e-9;
  double dir[3] = {0.3102, 0.5731, 0.7583};
  vtkMath::Normalize(dir);
  double a[3], z[3];
  for (int i = 0; i < 3; ++i) {
    a[i] = p[i] - reach * dir[i];
    z[i] = p[i] + reach * dir[i];
  }
  return this->Crossings(entry, p, z) % 2 == 1 && this->Crossings(entry, p, a) % 2 == 1;
}

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The smallest scale of the matrix's linear part (its smallest singular value).
double SmallestScale(vtkMatrix4x4* m) {
  double a[3][3], u[3][3], w[3], vt[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) a[i][j] = m->GetElement(i, j);
  }
  vtkMath::SingularValueDecomposition3x3(a, u, w, vt);
  return std::min({std::abs(w[0]), std::abs(w[1]), std::abs(w[2])});
}

double WorldDistance(vtkMatrix4x4* m, const double model[3], const double world[3]) {
  const double in[4] = {model[0], model[1], model[2], 1.0};
  double out[4];
  m->MultiplyPoint(in, out);
  return std::hypot(out[0] / out[3] - world[0], out[1] / out[3] - world[1],
                    out[2] / out[3] - world[2]);
}
}  // namespace

bool vgPickLocators::Near(vtkActor* actor, const double world[3], double radius, Proximity& out) {
  vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
  vtkDataSet* mesh = mapper ? mapper->GetInput() : nullptr;
  if (!mesh || mesh->GetNumberOfCells() == 0) return false;
  vtkMatrix4x4* m = actor->GetMatrix();
  const double scale = SmallestScale(m);
  if (!(scale > 1e-12)) return false;  // a degenerate matrix flattens the mesh to nothing
  vtkNew<vtkMatrix4x4> inverse;
  vtkMatrix4x4::Invert(m, inverse);
  const double w[4] = {world[0], world[1], world[2], 1.0};
  double h[4];
  inverse->MultiplyPoint(w, h);
  double p[3] = {h[0] / h[3], h[1] / h[3], h[2] / h[3]};
  Entry& entry = this->EntryFor(mesh);
  const double* b = mesh->GetBounds();
  const bool inBounds =
      p[0] >= b[0] && p[0] <= b[1] && p[1] >= b[2] && p[1] <= b[3] && p[2] >= b[4] && p[2] <= b[5];
  double closest[3], dist2 = 0;
  vtkIdType cellId = -1;
  int subId = 0, inside = 0;
  const bool near = entry.Locator->FindClosestPointWithinRadius(
                        p, radius / scale, closest, this->Cell, cellId, subId, dist2, inside) != 0;
  const double distance = near ? WorldDistance(m, closest, world) : kInfinity;
  if (inBounds && this->InsideClosed(entry, p)) {
    out = {true, distance <= radius ? distance : kInfinity};
    return true;
  }
  out = {false, distance};
  return distance <= radius;
}
