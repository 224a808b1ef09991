// The bytes Cyclone DDS puts on the wire for the ROS 2 messages (idl/ros2/), byte for byte
// against the layout ROS 2 defines for them: plain CDR (XCDR1), little endian, encapsulation
// CDR_LE; Header = Time {int32 sec; uint32 nanosec} then string frame_id (uint32 length with
// the NUL, the characters, the NUL); doubles aligned to 8 from the start of the body. And the
// DDS type names ROS 2's middleware uses (pkg::msg::dds_::Type_).
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include "test_domain.hpp"
#include "vg/dds/error.hpp"
#include "vg/ros2/convert.hpp"
#include "vg/ros2/ros_writer.hpp"

namespace vg::ros2 {
namespace {

static_assert(std::endian::native == std::endian::little);

using Bytes = std::vector<std::uint8_t>;

void put_u32(Bytes& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void put_f64(Bytes& b, double d) {
  std::uint64_t v;
  std::memcpy(&v, &d, 8);
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

// Writes `msg` on a ROS 2 topic of this participant and returns the serialised sample its own
// reader takes (dds_takecdr: the bytes as they go on the wire, encapsulation header first).
Bytes serialised(const dds_topic_descriptor_t* type, const std::string& topic, const void* msg) {
  const vg::dds::Participant p(vg::dds::test::test_domain());
  RosWriter writer(p, type, topic);
  const dds_entity_t t =
      dds_find_topic(DDS_FIND_SCOPE_PARTICIPANT, p.handle(), topic.c_str(), nullptr, DDS_SECS(1));
  vg::dds::Entity reader(vg::dds::check(
      dds_create_reader(p.handle(), t, vg::dds::Qos(ros_default_profile()).get(), nullptr),
      "dds_create_reader"));
  EXPECT_TRUE(writer.writer().wait_for_readers(1, std::chrono::seconds(2)));
  writer.write(msg);
  ddsi_serdata* sd = nullptr;
  dds_sample_info_t info{};
  int n = 0;
  for (int i = 0; i < 200 && n <= 0; ++i) {
    n = dds_takecdr(reader.get(), &sd, 1, &info, DDS_ANY_STATE);
    if (n <= 0) dds_sleepfor(DDS_MSECS(5));
  }
  EXPECT_EQ(n, 1);
  if (n != 1) return {};
  Bytes out(ddsi_serdata_size(sd));
  ddsi_serdata_to_ser(sd, 0, out.size(), out.data());
  ddsi_serdata_unref(sd);
  (void)dds_delete(t);
  return out;
}

// The encapsulation: CDR little endian, options = the count of padding bytes at the end.
Bytes body_of(const Bytes& ser, std::size_t* padding) {
  EXPECT_GE(ser.size(), 4u);
  EXPECT_EQ(ser[0], 0x00);
  EXPECT_EQ(ser[1], 0x01);  // CDR_LE (XCDR1)
  EXPECT_EQ(ser[2], 0x00);
  *padding = ser[3] & 0x3u;
  return Bytes(ser.begin() + 4, ser.end() - static_cast<std::ptrdiff_t>(*padding));
}

std::string hex(const Bytes& b) {
  std::string s;
  char buf[4];
  for (auto v : b) {
    std::snprintf(buf, sizeof buf, "%02x ", v);
    s += buf;
  }
  return s;
}

TEST(Ros2WireLayout, TypeNamesAreRos2s) {
  EXPECT_STREQ(geometry_msgs_msg_dds__PoseStamped__desc.m_typename,
               "geometry_msgs::msg::dds_::PoseStamped_");
  EXPECT_STREQ(geometry_msgs_msg_dds__PointStamped__desc.m_typename,
               "geometry_msgs::msg::dds_::PointStamped_");
  EXPECT_STREQ(std_msgs_msg_dds__Bool__desc.m_typename, "std_msgs::msg::dds_::Bool_");
  // No key: a ROS 2 topic is one instance.
  EXPECT_EQ(geometry_msgs_msg_dds__PoseStamped__desc.m_nkeys, 0u);
  EXPECT_EQ(geometry_msgs_msg_dds__PointStamped__desc.m_nkeys, 0u);
  EXPECT_EQ(std_msgs_msg_dds__Bool__desc.m_nkeys, 0u);
}

TEST(Ros2WireLayout, PoseStampedBytesAreRos2sLayout) {
  geometry_msgs_msg_dds__PoseStamped_ m{};
  m.header.stamp.sec = 1766530000;
  m.header.stamp.nanosec = 123456789;
  std::string frame = "vg_camera";
  m.header.frame_id = frame.data();
  m.pose.position = {0.1, -0.2, 0.5};
  m.pose.orientation = {0.5, -0.5, 0.25, 0.75};
  std::size_t padding = 0;
  const Bytes ser = serialised(&geometry_msgs_msg_dds__PoseStamped__desc, "rt/vg/test/pose", &m);
  const Bytes body = body_of(ser, &padding);

  Bytes want;
  put_u32(want, 1766530000);  // header.stamp.sec (int32)
  put_u32(want, 123456789);   // header.stamp.nanosec (uint32)
  put_u32(want, 10);          // header.frame_id: length with the NUL
  for (char c : std::string("vg_camera")) want.push_back(static_cast<std::uint8_t>(c));
  want.push_back(0);
  want.push_back(0);  // offset 22 -> 24: padding to the doubles' 8-byte alignment
  want.push_back(0);
  for (double d : {0.1, -0.2, 0.5}) put_f64(want, d);         // pose.position x y z
  for (double d : {0.5, -0.5, 0.25, 0.75}) put_f64(want, d);  // pose.orientation x y z w
  ASSERT_EQ(want.size(), 80u);
  EXPECT_EQ(body, want) << "got  " << hex(body) << "\nwant " << hex(want);
  std::printf(
      "PoseStamped: %zu bytes (4 encapsulation + %zu body + %zu padding) as ROS 2 lays "
      "them out\n",
      ser.size(), body.size(), padding);
}

TEST(Ros2WireLayout, PointStampedAndBoolBytesAreRos2sLayout) {
  geometry_msgs_msg_dds__PointStamped_ m{};
  m.header.stamp.sec = 7;
  m.header.stamp.nanosec = 999999999;
  std::string frame = "screen";
  m.header.frame_id = frame.data();
  m.point = {512.25, 384.5, 0.0};
  std::size_t padding = 0;
  const Bytes body = body_of(
      serialised(&geometry_msgs_msg_dds__PointStamped__desc, "rt/vg/test/cursor", &m), &padding);
  Bytes want;
  put_u32(want, 7);
  put_u32(want, 999999999);
  put_u32(want, 7);  // "screen" + NUL
  for (char c : std::string("screen")) want.push_back(static_cast<std::uint8_t>(c));
  want.push_back(0);
  for (int i = 0; i < 5; ++i) want.push_back(0);  // offset 19 -> 24
  for (double d : {512.25, 384.5, 0.0}) put_f64(want, d);
  EXPECT_EQ(body, want) << "got  " << hex(body) << "\nwant " << hex(want);

  std_msgs_msg_dds__Bool_ b{};
  b.data = true;
  const Bytes bool_body =
      body_of(serialised(&std_msgs_msg_dds__Bool__desc, "rt/vg/test/trigger", &b), &padding);
  EXPECT_EQ(bool_body, Bytes{0x01}) << hex(bool_body);
  std::printf(
      "PointStamped: %zu body bytes, Bool: %zu body byte (+%zu padding) as ROS 2 lays "
      "them out\n",
      body.size(), bool_body.size(), padding);
}

}  // namespace
}  // namespace vg::ros2
