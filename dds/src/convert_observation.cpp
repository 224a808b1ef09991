// record::Observation6Sample <-> vg_msg_Observation6 (idl/vg_topics.idl): the header, the
// camera id (the second key), the single-view pose (zeros on the wire when not tracking) and
// the first point_count of the 16 points.
#include <algorithm>
#include <cstring>
#include <string>

#include "vg/dds/convert.hpp"

namespace vg::dds {
namespace {

template <std::size_t N>
void copy_text(char (&dst)[N], const std::string& src) {
  const std::size_t n = std::min(src.size(), N - 1);  // validate() has checked the length
  std::memcpy(dst, src.data(), n);
  dst[n] = '\0';
}

template <std::size_t N>
std::string read_text(const char (&src)[N]) {
  return std::string(src, strnlen(src, N));
}

template <std::size_t N>
void put_array(double (&dst)[N], const std::array<double, N>& src) {
  std::copy(src.begin(), src.end(), dst);
}

template <std::size_t N>
std::array<double, N> get_array(const double (&src)[N]) {
  std::array<double, N> out{};
  std::copy(src, src + N, out.begin());
  return out;
}

constexpr std::size_t kWirePoints =
    sizeof(vg_msg_Observation6::points) / sizeof(vg_msg_ObservedLed);
static_assert(kWirePoints == record::kMaxObservedLeds, "the IDL's points[] and the record's bound");

}  // namespace

vg_msg_Observation6 to_wire(const record::Observation6Sample& s) {
  record::validate(s);
  vg_msg_Observation6 w{};
  copy_text(w.device_id, s.header.device);
  copy_text(w.camera_id, s.camera);
  w.frame = s.header.frame;
  w.capture_ns = s.header.capture_ns;
  w.publish_ns = s.header.publish_ns;
  w.state = s.state == record::TrackingState::Tracking       ? vg_msg_TRACKING
            : s.state == record::TrackingState::Initialising ? vg_msg_INITIALISING
                                                             : vg_msg_LOST;
  if (s.position_m) put_array(w.position_m, *s.position_m);
  if (s.quaternion_wxyz) put_array(w.quaternion_wxyz, *s.quaternion_wxyz);
  w.point_count = static_cast<std::uint16_t>(s.points.size());
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const record::ObservedLed& p = s.points[i];
    vg_msg_ObservedLed& q = w.points[i];
    q.led = static_cast<std::uint16_t>(p.led);
    put_array(q.model_m, p.model_m);
    put_array(q.normalised, p.normalised);
    q.sigma = p.sigma;
  }
  return w;
}

record::Observation6Sample from_wire(const vg_msg_Observation6& w) {
  record::Observation6Sample s;
  s.header = {read_text(w.device_id), w.frame, w.capture_ns, w.publish_ns};
  s.camera = read_text(w.camera_id);
  s.state = w.state == vg_msg_TRACKING       ? record::TrackingState::Tracking
            : w.state == vg_msg_INITIALISING ? record::TrackingState::Initialising
                                             : record::TrackingState::Lost;
  if (s.state == record::TrackingState::Tracking) {
    s.position_m = get_array(w.position_m);
    s.quaternion_wxyz = get_array(w.quaternion_wxyz);
  }
  if (w.point_count > kWirePoints)
    throw record::InvalidSample("points", std::to_string(w.point_count) + " points, at most " +
                                              std::to_string(kWirePoints));
  s.points.resize(w.point_count);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const vg_msg_ObservedLed& q = w.points[i];
    s.points[i] = {q.led, get_array(q.model_m), get_array(q.normalised), q.sigma};
  }
  record::validate(s);
  return s;
}

}  // namespace vg::dds
