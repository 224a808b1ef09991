#pragma once
// GoogleTest assertions of vgInteractionCheck (header only: include it where gtest is):
//
//   EXPECT_TRUE(vgPassed(check, check->PropAt(cube, 0.1, 0, 0, 0.002)));
//
// passes with, or fails with, the check's detail ("at (0.0991, 0, 0), 0.9 mm from expected").
#include <gtest/gtest.h>

#include "vg/vtk/vgInteractionCheck.h"

inline ::testing::AssertionResult vgPassed(const vgInteractionCheck* check, bool passed) {
  return (passed ? ::testing::AssertionSuccess() : ::testing::AssertionFailure())
         << check->GetDetail();
}
