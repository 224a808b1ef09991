#pragma once
// Cell locators, one per pickable actor's mesh, built once and rebuilt only when the mesh
// changes (its MTime). The laser's vtkCellPicker gets those of the meshes of at least
// MinimumCells cells: a laser pick costs a walk down a static cell locator instead of a test
// of every cell of every mesh. The grab asks how near a world point is to an actor's geometry
// (Proximity): any mesh's locator is built the first time it is asked (docs/vtk.md, "Picking").
#include <cstddef>
#include <vector>

#include <vtkObject.h>
#include <vtkSmartPointer.h>

class vtkActor;
class vtkCellPicker;
class vtkDataSet;
class vtkGenericCell;
class vtkStaticCellLocator;

class vgPickLocators : public vtkObject {
 public:
  static vgPickLocators* New();
  vtkTypeMacro(vgPickLocators, vtkObject)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Meshes with fewer cells are picked without a locator (the picker's own test is as fast).
  vtkSetMacro(MinimumCells, vtkIdType);
  vtkGetMacro(MinimumCells, vtkIdType);

  // Gives `picker` (may be null) a locator for the mesh of each actor of at least
  // MinimumCells cells (built now); drops the locators of meshes no actor shows any more.
  void Track(vtkCellPicker* picker, const std::vector<vtkActor*>& actors);
  // Before a pick: rebuilds the picker's locators whose mesh changed since it was built.
  void Refresh();

  // Where a world point is from an actor's geometry (its mesh under the actor's matrix).
  struct Proximity {
    bool Inside{false};  // within a closed surface of the mesh
    // World distance to the nearest point of the mesh's cells; infinity inside when that is
    // farther than the radius (not searched further).
    double Distance{0};
  };
  // Fills `out` and returns true when `world` is inside a closed surface of the actor's mesh
  // or within `radius` (world units) of its cells; false otherwise (and for an actor without
  // cells). The search runs in the actor's model coordinates with the radius divided by the
  // matrix's smallest scale; the distance is measured in the world (under a non-uniform scale
  // it is that of the nearest point in model coordinates).
  bool Near(vtkActor* actor, const double world[3], double radius, Proximity& out);

  // The picker's locators (one per mesh of at least MinimumCells cells).
  std::size_t GetNumberOfLocators() const;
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
    vtkDataSet* Mesh;  // kept alive by its locator
    vtkSmartPointer<vtkStaticCellLocator> Locator;
    vtkMTimeType BuiltFor;  // 0: not built yet
    bool ForPicker;
  };
  void Build(Entry& entry);
  Entry& EntryFor(vtkDataSet* mesh);
  bool InsideClosed(Entry& entry, const double model[3]);
  int Crossings(Entry& entry, const double from[3], const double to[3]);
  vtkSmartPointer<vtkCellPicker> Picker;
  vtkSmartPointer<vtkGenericCell> Cell;
  std::vector<Entry> Entries;
  vtkIdType MinimumCells{1000};
  int Builds{0};
  double BuildSeconds{0};
};
