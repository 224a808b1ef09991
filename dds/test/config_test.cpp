#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_domain.hpp"
#include "vg/dds/error.hpp"
#include "vg/dds/reader.hpp"
#include "vg/dds/writer.hpp"

namespace vg::dds {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;

std::filesystem::path temp_file(const char* name, const std::string& text) {
  const auto path =
      std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(Config, MissingFileIsAClearError) {
  try {
    Participant::with_config_file(test::test_domain(), "/no/such/cyclonedds.xml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot read DDS configuration file"));
    EXPECT_THAT(e.what(), HasSubstr("/no/such/cyclonedds.xml"));
  }
}

TEST(Config, MalformedFileIsAClearError) {
  const auto path = temp_file("broken.xml",
                              "<CycloneDDS><Domain><General><NetworkInterfaceAddress>"
                              "</Domain></CycloneDDS>");
  try {
    Participant::with_config_file(test::test_domain(), path);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
    EXPECT_THAT(e.what(), HasSubstr("failed to load"));
    EXPECT_LT(e.code(), 0);
  }
  std::filesystem::remove(path);
}

TEST(Config, UnknownSettingIsRejected) {
  const auto path = temp_file("unknown.xml",
                              "<CycloneDDS><Domain Id=\"any\"><General><NoSuchSetting>1"
                              "</NoSuchSetting></General></Domain></CycloneDDS>");
  EXPECT_THROW(Participant::with_config_file(test::test_domain(), path), ConfigError);
  std::filesystem::remove(path);
}

TEST(Config, TheProjectLoopbackFileLoadsAndCarriesTraffic) {
  const char* src = std::getenv("VG_SOURCE_DIR");
  if (!src) GTEST_SKIP() << "VG_SOURCE_DIR not set (run through ctest)";
  const auto file = std::filesystem::path(src) / "config" / "cyclonedds-loopback.xml";
  Participant p = Participant::with_config_file(test::test_domain(), file);
  Reader<vg_msg_Trigger> reader(p);
  Writer<vg_msg_Trigger> writer(p);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  vg_msg_Trigger t{};
  t.frame = 3;
  writer.write(t);
  ASSERT_TRUE(reader.wait_for_data(2s));
  EXPECT_EQ(reader.take_all().at(0).frame, 3);
  // The domain exists now with this configuration: another one is refused, clearly.
  EXPECT_THAT([&] { Participant::with_config_file(test::test_domain(), file); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("already exists")));
}

TEST(Config, BrokenCycloneddsUriIsAClearErrorNamingIt) {
  const char* saved = std::getenv("CYCLONEDDS_URI");
  const std::string restore = saved ? saved : "";
  const auto path = temp_file("env-broken.xml", "<CycloneDDS><Domain><Oops></Domain>");
  ::setenv("CYCLONEDDS_URI", ("file://" + path.string()).c_str(), 1);
  try {
    Participant p(test::test_domain());
    ADD_FAILURE() << "a participant was created from a broken configuration";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("CYCLONEDDS_URI=file://" + path.string()));
    EXPECT_THAT(e.what(), HasSubstr("cannot create a DDS participant"));
  }
  if (saved)
    ::setenv("CYCLONEDDS_URI", restore.c_str(), 1);
  else
    ::unsetenv("CYCLONEDDS_URI");
  std::filesystem::remove(path);
}

// Cyclone DDS itself takes an empty file as no settings and starts with its defaults
// (multicast on the first interface): a configuration truncated while a process reads it, or
// never written, must not put DDS on another network.
TEST(Config, EmptyConfigurationFileIsRefusedNotReplacedByDefaults) {
  const auto path = temp_file("empty.xml", " \n\t\n");
  EXPECT_THAT([&] { Participant::with_config_file(test::test_domain(), path); },
              ::testing::ThrowsMessage<ConfigError>(
                  testing::AllOf(HasSubstr(path.string()), HasSubstr("is empty"))));
  const char* saved = std::getenv("CYCLONEDDS_URI");
  const std::string restore = saved ? saved : "";
  for (const std::string& uri :
       {"file://" + path.string(), path.string(),
        "<Tracing><Verbosity>warning</Verbosity></Tracing>,file://" + path.string()}) {
    ::setenv("CYCLONEDDS_URI", uri.c_str(), 1);
    EXPECT_THAT([&] { Participant p(test::test_domain()); },
                ::testing::ThrowsMessage<ConfigError>(testing::AllOf(
                    HasSubstr(path.string()), HasSubstr("is empty"), HasSubstr("CYCLONEDDS_URI="))))
        << uri;
  }
  if (saved)
    ::setenv("CYCLONEDDS_URI", restore.c_str(), 1);
  else
    ::unsetenv("CYCLONEDDS_URI");
  std::filesystem::remove(path);
}

TEST(Config, BadDomainEnvironmentIsAClearError) {
  ::setenv("VG_DOMAIN", "seven", 1);
  EXPECT_THAT([] { domain_from_env(); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("VG_DOMAIN")));
  ::setenv("VG_DOMAIN", "7", 1);
  EXPECT_EQ(domain_from_env(), 7);
  ::unsetenv("VG_DOMAIN");
}

TEST(Config, AToolsDomainOptionWinsOverTheEnvironment) {
  const char* test_domain = std::getenv("VG_TEST_DOMAIN");
  const std::string saved = test_domain ? test_domain : "";
  ::unsetenv("VG_TEST_DOMAIN");
  ::setenv("VG_DOMAIN", "7", 1);
  EXPECT_EQ(domain_or_env(3), 3);
  EXPECT_EQ(domain_or_env(0), 0);
  EXPECT_EQ(domain_or_env(-1), 7);  // not given
  ::unsetenv("VG_DOMAIN");
  EXPECT_EQ(domain_or_env(-1), 0);
  EXPECT_THAT([] { domain_or_env(233); }, ::testing::ThrowsMessage<std::invalid_argument>(
                                              HasSubstr("233 is not a DDS domain id")));
  if (test_domain) ::setenv("VG_TEST_DOMAIN", saved.c_str(), 1);
}

}  // namespace
}  // namespace vg::dds
