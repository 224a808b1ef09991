#include "vg/vtk/vgStatusOverlay.h"

#include <vtkObjectFactory.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

vtkStandardNewMacro(vgStatusOverlay)

vgStatusOverlay::vgStatusOverlay() {
  vtkTextProperty* p = this->Actor->GetTextProperty();
  p->SetFontSize(13);
  p->SetFontFamilyToCourier();
  p->SetColor(0.95, 0.95, 0.85);
  p->SetBackgroundColor(0, 0, 0);
  p->SetBackgroundOpacity(0.45);
  this->Actor->SetDisplayPosition(8, 8);
  this->Actor->SetPickable(false);
}

vgStatusOverlay::~vgStatusOverlay() = default;

void vgStatusOverlay::AddToRenderer(vtkRenderer* renderer) { renderer->AddActor2D(this->Actor); }

void vgStatusOverlay::RemoveFromRenderer(vtkRenderer* renderer) {
  renderer->RemoveActor2D(this->Actor);
}

void vgStatusOverlay::SetText(const std::string& text) {
  if (text == this->Text) return;
  this->Text = text;
  this->Actor->SetInput(text.c_str());
}

void vgStatusOverlay::SetVisibility(bool visible) { this->Actor->SetVisibility(visible); }

void vgStatusOverlay::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Text: " << this->Text << "\n";
}
