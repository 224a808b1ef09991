#include <stdexcept>

#include <gtest/gtest.h>

#include "vg/filter/none_pose_filter.hpp"
#include "vg/filter/pose_filter_factory.hpp"

namespace vg::filter {
namespace {

constexpr Nanos kPeriod = 16'666'667;

PoseSample sample(int i, double speed) {
  PoseSample s;
  s.stamp_ns = i * kPeriod;
  s.position_m = {speed * i / 60.0, 0.0, 0.3};
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * i / 60.0, Eigen::Vector3d::UnitZ()));
  return s;
}

TEST(PoseFilterFactory, MakesTheNamedFiltersAndRejectsOthers) {
  EXPECT_EQ(make_pose_filter("none")->name(), "none");
  EXPECT_EQ(make_pose_filter("oneeuro")->name(), "oneeuro");
  EXPECT_EQ(pose_filter_names().size(), 2u);
  try {
    make_pose_filter("kalman");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("oneeuro"), std::string::npos);
  }
}

TEST(PoseFilterFactory, KindsByNameAndBack) {
  for (const std::string_view name : pose_filter_names())
    EXPECT_EQ(to_string(parse_pose_filter_kind(name)), name);
  EXPECT_EQ(parse_pose_filter_kind("oneeuro"), PoseFilterKind::OneEuro);
  EXPECT_EQ(make_pose_filter(PoseFilterKind::None)->name(), "none");
  EXPECT_THROW(parse_pose_filter_kind("kalman"), std::invalid_argument);
}

TEST(NoneFilter, PassesSamplesThrough) {
  auto f = make_pose_filter("none");
  for (int i = 0; i < 10; ++i) {
    const PoseSample in = sample(i, 0.5);
    const PoseSample out = f->apply(in);
    EXPECT_EQ(out.stamp_ns, in.stamp_ns);
    EXPECT_EQ(out.position_m, in.position_m);
    EXPECT_LT(out.orientation.angularDistance(in.orientation), 1e-15);
  }
}

TEST(OneEuroPoseFilter, PredictionCompensatesTheLagOfConstantMotion) {
  OneEuroPoseFilter plain;
  OneEuroPoseParams with_prediction;
  with_prediction.prediction_s = 0.05;  // 50 ms latency to compensate
  OneEuroPoseFilter predicting(with_prediction);
  double plain_error = 0, predicted_error = 0;
  for (int i = 0; i < 120; ++i) {
    const PoseSample in = sample(i, 0.5);
    const PoseSample ahead = sample(i + 3, 0.5);  // where the device is 50 ms later
    plain_error = (plain.apply(in).position_m - ahead.position_m).norm();
    const PoseSample p = predicting.apply(in);
    predicted_error = (p.position_m - ahead.position_m).norm();
    EXPECT_EQ(p.stamp_ns, in.stamp_ns);
  }
  EXPECT_GT(plain_error, 0.02);  // 50 ms at 0.5 m/s is 25 mm
  EXPECT_LT(predicted_error, 0.003);
}

TEST(OneEuroPoseFilter, ResetForgetsTheHistory) {
  OneEuroPoseFilter f;
  for (int i = 0; i < 10; ++i) f.apply(sample(i, 0.0));
  f.reset();
  PoseSample jump = sample(11, 0.0);
  jump.position_m.x() = 1.0;
  EXPECT_DOUBLE_EQ(f.apply(jump).position_m.x(), 1.0);
}

}  // namespace
}  // namespace vg::filter
