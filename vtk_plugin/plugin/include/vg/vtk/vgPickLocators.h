#pragma once
// Cell locators for a vtkCellPicker, one per pickable actor's mesh, built once and rebuilt only
// when the mesh changes (its MTime): with them a laser pick costs a walk down a static cell
// locator instead of a test of every cell of every mesh (docs/vtk.md, "Picking").
#include <cstddef>
#include <vector>

#include <vtkObject.h>
#include <vtkSmartPointer.h>

class vtkActor;
class vtkCellPicker;
class vtkDataSet;
class vtkStaticCellLocator;

class vgPickLocators : public vtkObject {
 public:
  static vgPickLocators* New();
  vtkTypeMacro(vgPickLocators, vtkObject)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Meshes with fewer cells are picked without a locator (the picker's own test is as fast).
  vtkSetMacro(MinimumCells, vtkIdType);
  vtkGetMacro(MinimumCells, vtkIdType);

  // Gives `picker` a locator for the mesh of each actor (built now); drops the others.
  void Track(vtkCellPicker* picker, const std::vector<vtkActor*>& actors);
  // Before a pick: rebuilds the locators whose mesh changed since it was built.
  void Refresh();

  std::size_t GetNumberOfLocators() const { return this->Entries.size(); }
  // Locator builds so far (the first build of each counts) and their total time.
  int GetBuildCount() const { return this->Builds; }
  double GetBuildSeconds() const { return this->BuildSeconds; }

 protected:
  vgPickLocators();
  ~vgPickLocators() override;

 private:
  vgPickLocators(const vgPickLocators&) = delete;
  void operator=(const vgPickLocators&) = delete;
  struct Entry {
    vtkDataSet* Mesh;
    vtkSmartPointer<vtkStaticCellLocator> Locator;
    vtkMTimeType BuiltFor;
  };
  void Build(Entry& entry);
  vtkSmartPointer<vtkCellPicker> Picker;
  std::vector<Entry> Entries;
  vtkIdType MinimumCells{1000};
  int Builds{0};
  double BuildSeconds{0};
};
