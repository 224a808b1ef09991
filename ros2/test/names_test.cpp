// ROS 2 topic names of the devices and the frame ids the bridge accepts.
#include "vg/ros2/names.hpp"

#include <gtest/gtest.h>

namespace vg::ros2 {
namespace {

TEST(Ros2Names, TopicNamesCarryTheRtPrefix) {
  EXPECT_EQ(dds_topic_name("mouse6d", RosTopic::Pose), "rt/vg/mouse6d/pose");
  EXPECT_EQ(dds_topic_name("mouse6d", RosTopic::Trigger), "rt/vg/mouse6d/trigger");
  EXPECT_EQ(dds_topic_name("laser", RosTopic::Cursor), "rt/vg/laser/cursor");
}

TEST(Ros2Names, DeviceIdsThatAreNoRosNameTokenAreRefusedWithTheReason) {
  EXPECT_FALSE(device_token_error("mouse6d"));
  EXPECT_FALSE(device_token_error("left_hand_2"));
  EXPECT_EQ(device_token_error(""), "empty device id");
  EXPECT_EQ(device_token_error("6dof"), "a ROS 2 name token must not start with a digit");
  EXPECT_EQ(device_token_error("left-hand"),
            "a ROS 2 name token holds only letters, digits and '_'");
  EXPECT_TRUE(device_token_error("a/b"));
  EXPECT_TRUE(device_token_error("a b"));
}

TEST(Ros2Names, FrameIds) {
  EXPECT_FALSE(frame_id_error("vg_camera"));
  EXPECT_FALSE(frame_id_error("robot/camera_link.optical-1"));
  EXPECT_EQ(frame_id_error(""), "empty frame id");
  EXPECT_EQ(frame_id_error("/map"), "a leading '/' (tf2 refuses it)");
  EXPECT_TRUE(frame_id_error("cam era"));
  EXPECT_TRUE(frame_id_error(std::string(256, 'a')));
  EXPECT_FALSE(frame_id_error(std::string(255, 'a')));
}

}  // namespace
}  // namespace vg::ros2
