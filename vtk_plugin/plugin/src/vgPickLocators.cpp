#include "vg/vtk/vgPickLocators.h"

#include <algorithm>
#include <chrono>

#include <vtkActor.h>
#include <vtkCellPicker.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
#include <vtkObjectFactory.h>
#include <vtkStaticCellLocator.h>

vtkStandardNewMacro(vgPickLocators);

vgPickLocators::vgPickLocators() = default;
vgPickLocators::~vgPickLocators() = default;

void vgPickLocators::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Locators: " << this->Entries.size() << " (built " << this->Builds << " times, "
     << this->BuildSeconds << " s)\n";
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
    if (!mesh || mesh->GetNumberOfCells() < this->MinimumCells) continue;
    const auto same = [mesh](const Entry& e) { return e.Mesh == mesh; };
    if (std::any_of(kept.begin(), kept.end(), same)) continue;  // actors sharing one mesh
    auto old = std::find_if(this->Entries.begin(), this->Entries.end(), same);
    if (old != this->Entries.end()) {
      kept.push_back(*old);
    } else {
      kept.push_back({mesh, vtkSmartPointer<vtkStaticCellLocator>::New(), 0});
      this->Build(kept.back());
    }
  }
  this->Entries = std::move(kept);
  if (picker) {
    for (const Entry& e : this->Entries) picker->AddLocator(e.Locator);
  }
}

void vgPickLocators::Refresh() {
  for (Entry& e : this->Entries) {
    if (e.Mesh->GetMTime() != e.BuiltFor) this->Build(e);
  }
}
