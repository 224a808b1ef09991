#pragma once
// The DDS domain of this test binary: VG_TEST_DOMAIN (set by vg_add_gtest), else the id
// CMake assigned at build time.
#include "vg/dds/participant.hpp"

namespace vg::dds::test {

inline dds_domainid_t test_domain() {
#ifdef VG_TEST_DOMAIN_DEFAULT
  return domain_from_env(VG_TEST_DOMAIN_DEFAULT);
#else
  return domain_from_env(0);
#endif
}

}  // namespace vg::dds::test
