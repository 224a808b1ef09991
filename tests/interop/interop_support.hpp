#pragma once
// What the Fast DDS interoperability tests share: the DDS domain of the test, the monotonic
// clock the tracker stamps with, and a Fast DDS probe started with the project's loopback profile.
#include <time.h>

#include <cstdlib>
#include <string>

namespace vg::app::interop {

inline std::string domain() {
  const char* d = std::getenv("VG_TEST_DOMAIN");
  return d ? d : std::to_string(VG_TEST_DOMAIN_DEFAULT);
}

inline long long now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

// `probe_exe` with config/fastdds-loopback.xml as Fast DDS's default profile.
inline std::string with_loopback_profile(const char* probe_exe) {
  const char* src = std::getenv("VG_SOURCE_DIR");
  const std::string profile = std::string(src ? src : ".") + "/config/fastdds-loopback.xml";
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE", profile.c_str(), 1);
  return probe_exe;
}

}  // namespace vg::app::interop
