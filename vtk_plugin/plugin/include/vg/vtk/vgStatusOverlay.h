#pragma once
// The tracker's status in a corner of the view: each role's device and state, the tracker's
// own status message, and how many samples were dropped.
#include <string>

#include <vtkNew.h>
#include <vtkObject.h>

class vtkRenderer;
class vtkTextActor;

class vgStatusOverlay : public vtkObject {
 public:
  static vgStatusOverlay* New();
  vtkTypeMacro(vgStatusOverlay, vtkObject)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void AddToRenderer(vtkRenderer* renderer);
  void RemoveFromRenderer(vtkRenderer* renderer);
  void SetText(const std::string& text);
  const std::string& GetText() const { return this->Text; }
  vtkTextActor* GetActor() const { return this->Actor; }
  void SetVisibility(bool visible);

 protected:
  vgStatusOverlay();
  ~vgStatusOverlay() override;

 private:
  vgStatusOverlay(const vgStatusOverlay&) = delete;
  void operator=(const vgStatusOverlay&) = delete;
  vtkNew<vtkTextActor> Actor;
  std::string Text;
};
