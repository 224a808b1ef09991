#pragma once
// Manipulation with the 6-DOF mouse: a 3-D cursor and ray follow the hand (world pose); a
// trigger press with the cursor inside a pickable object's closed surface or within GrabRadius
// of its cells grabs it (the nearest), the object then follows the hand rigidly,
// and the release drops it where it is. The object's motion is the scene view's (composed on
// top of the actor's own transform, vgSceneView::SetMotion).
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkSmartPointer.h>

class vtkActor;
class vtkMatrix4x4;
class vtkRenderer;
class vgPickLocators;
class vgSceneView;

class vgManipulator : public vtkObject {
 public:
  static vgManipulator* New();
  vtkTypeMacro(vgManipulator, vtkObject)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetSceneView(vgSceneView* view);
  // Adds the cursor and ray actors to the renderer (hidden until the first hand pose).
  void AddToRenderer(vtkRenderer* renderer);
  void RemoveFromRenderer(vtkRenderer* renderer);

  vtkSetMacro(GrabRadius, double)  // metres from an object's geometry that still grab it
  vtkGetMacro(GrabRadius, double)
  // The cell locators the grab asks (vgPickLocators::Near). By default the manipulator's own;
  // the tracker style gives it the laser's, so that each mesh has one locator.
  void SetPickLocators(vgPickLocators* locators);
  vgPickLocators* GetPickLocators() const;
  vtkSetMacro(RayLength, double)
  vtkGetMacro(RayLength, double)

  // The hand's world pose (rigid): moves the cursor only.
  void ShowHand(vtkMatrix4x4* world);
  // The hand's world pose (rigid). Moves the cursor, and the grabbed object with it; returns
  // true when it moved a grabbed object.
  bool SetHandPose(vtkMatrix4x4* world);
  bool HasHandPose() const { return this->HaveHand; }
  // Trigger press: grabs the pickable object nearest to the cursor (FindNearest).
  // Returns true when something was grabbed.
  bool Press();
  void Release();
  // Tracking lost: hold everything; the next hand pose re-anchors a held object so it does
  // not jump by however far the hand moved meanwhile.
  void Suspend();
  void SetLost(bool lost);  // shows the state: the cursor turns red while lost

  vtkActor* GetGrabbed() const;
  vtkActor* GetCursorActor() const { return this->Cursor; }
  vtkActor* GetRayActor() const { return this->Ray; }
  // The visible pickable object nearest to a world point: among those whose closed surface
  // contains it, the one whose surface is nearest within GrabRadius, else the smallest of
  // them (the innermost); when none contains it, the one whose cells are nearest, within
  // GrabRadius. nullptr when none is.
  vtkActor* FindNearest(const double point[3]) const;

 protected:
  vgManipulator();
  ~vgManipulator() override;

 private:
  vgManipulator(const vgManipulator&) = delete;
  void operator=(const vgManipulator&) = delete;
  void Anchor();

  vtkSmartPointer<vgSceneView> View;
  vtkSmartPointer<vgPickLocators> Locators;
  bool OwnLocators{true};
  vtkNew<vtkActor> Cursor;
  vtkNew<vtkActor> Ray;
  vtkNew<vtkMatrix4x4> Hand;
  vtkNew<vtkMatrix4x4> HandAtGrab;
  vtkNew<vtkMatrix4x4> MotionAtGrab;
  vtkActor* Held{nullptr};
  bool HaveHand{false};
  bool NeedAnchor{false};
  double GrabRadius{0.03};
  double RayLength{0.5};
};
