// The new user's run over real DDS: vgAttachTrackerStyle subscribes (the project's loopback
// configuration, CTest's VG_TEST_DOMAIN), a publisher in the same process plays the tracker,
// and the application's actor is grabbed, moved and released, then the tracker detached.
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "app_under_test.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/sample_publisher.hpp"
#include "vg/vtk/vgAttach.h"
#include "vg/vtk/vgManipulator.h"

namespace {

int TestDomain() {
  const char* d = std::getenv("VG_TEST_DOMAIN");
  return d ? std::atoi(d) : VG_TEST_DOMAIN_DEFAULT;
}

// Publishes one sample and runs the attached tracker's timer tick once the listener saw it.
struct Tracker {
  explicit Tracker(int domain) : participant(domain), publisher(participant) {
    for (auto kind : {vg::dds::TopicKind::Pose6, vg::dds::TopicKind::Trigger})
      publisher.prepare(kind);
  }
  bool Connected() {
    return publisher.wait_for_readers(vg::dds::TopicKind::Pose6, 1, std::chrono::seconds(10)) &&
           publisher.wait_for_readers(vg::dds::TopicKind::Trigger, 1, std::chrono::seconds(10));
  }
  bool Send(vgInteractorStyleTracker* style, vtkRenderWindowInteractor* interactor,
            const vg::record::Sample& s) {
    const auto seen = style->GetInputSource()->GetSeenCount();
    publisher.publish(s);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (style->GetInputSource()->GetSeenCount() == seen) {
      if (std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    int id = style->GetInputTimerId();
    interactor->InvokeEvent(vtkCommand::TimerEvent, &id);  // the interactor's timer firing
    return true;
  }
  vg::dds::Participant participant;
  vg::dds::SamplePublisher publisher;
};

TEST(AttachOverDds, GrabMoveReleaseDetach) {
  vg::test::App app;
  const std::string observers = vg::test::Observers(app.interactor);
  vgInteractorStyleTracker* style =
      vgAttachTrackerStyle(app.interactor, app.renderer, nullptr, TestDomain());
  ASSERT_NE(style, nullptr);
  Tracker tracker(TestDomain());
  ASSERT_TRUE(tracker.Connected());
  vg::test::Feeder samples(style);  // only builds the samples here
  const auto before = vg::test::Translation(app.right->GetMatrix());
  ASSERT_TRUE(tracker.Send(style, app.interactor, samples.PoseAt({0.2, 0.0, 0.0})));
  vg::record::TriggerSample press;
  press.header = {"mouse6d", 100, 100 * 16'666'667, 0};
  press.pressed = true;
  ASSERT_TRUE(tracker.Send(style, app.interactor, press));
  EXPECT_EQ(style->GetManipulator()->GetGrabbed(), app.right.Get());
  ASSERT_TRUE(tracker.Send(style, app.interactor, samples.PoseAt({0.2, 0.06, 0.0})));
  vg::record::TriggerSample release = press;
  release.header.frame = 101;
  release.header.capture_ns = 101 * 16'666'667;
  release.pressed = false;
  ASSERT_TRUE(tracker.Send(style, app.interactor, release));
  EXPECT_EQ(style->GetManipulator()->GetGrabbed(), nullptr);
  EXPECT_NEAR(vg::test::Translation(app.right->GetMatrix())[1] - before[1], 0.06, 1e-9);
  EXPECT_DOUBLE_EQ(app.right->GetPosition()[0], 0.2);
  EXPECT_EQ(app.right->GetProperty(), app.shared.Get());
  vgDetachTrackerStyle(style);  // the interactor's reference goes: the style is deleted
  EXPECT_EQ(app.interactor->GetInteractorStyle(), app.trackball.Get());
  EXPECT_EQ(vg::test::Observers(app.interactor), observers);
}

}  // namespace
