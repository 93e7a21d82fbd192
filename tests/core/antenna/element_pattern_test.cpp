// Tests of the TR 36.873 Table 7.1-1 element pattern as the paper writes it (Section II-B):
// theta_3dB = phi_3dB = 65 deg, SLA_v = A_m = 30 dB, G_E,max = 8 dBi.
#include "skylink/antenna/element_pattern.hpp"

#include <gtest/gtest.h>

namespace skylink {
namespace {

TEST(ElementPattern, MaximumAtBoresightOnTheHorizon) {
  const ElementPattern e{AntennaConfig{}};
  EXPECT_EQ(e.gain_dBi(90.0, 0.0), 8.0);
  EXPECT_EQ(e.vertical_dB(90.0), 0.0);
  EXPECT_EQ(e.horizontal_dB(0.0), 0.0);
  EXPECT_EQ(e.max_gain_dBi(), 8.0);
  for (double theta = 0.0; theta <= 180.0; theta += 1.0) {
    for (double phi = -180.0; phi <= 180.0; phi += 1.0) {
      ASSERT_LE(e.gain_dBi(theta, phi), 8.0);
    }
  }
}

TEST(ElementPattern, VerticalAndHorizontalAtHandPoints) {
  const ElementPattern e{AntennaConfig{}};
  // One beamwidth off: 12 (65 / 65)^2 = 12 dB.
  EXPECT_DOUBLE_EQ(e.vertical_dB(90.0 + 65.0), -12.0);
  EXPECT_DOUBLE_EQ(e.vertical_dB(90.0 - 65.0), -12.0);
  EXPECT_DOUBLE_EQ(e.horizontal_dB(65.0), -12.0);
  EXPECT_DOUBLE_EQ(e.horizontal_dB(-65.0), -12.0);
  // Half a beamwidth: 12 / 4 = 3 dB, the 3 dB point.
  EXPECT_DOUBLE_EQ(e.vertical_dB(90.0 + 32.5), -3.0);
  EXPECT_DOUBLE_EQ(e.horizontal_dB(32.5), -3.0);
  // 12 deg below the horizon (the default tilt): 12 (12 / 65)^2 = 1728 / 4225 = 0.408994 dB.
  EXPECT_NEAR(e.vertical_dB(102.0), -0.408994, 1e-6);
  // Straight up: 12 (90 / 65)^2 = 23.005917 dB, below SLA_v = 30.
  EXPECT_NEAR(e.vertical_dB(0.0), -23.005917, 1e-6);
  // Straight behind: 12 (180 / 65)^2 = 92.02 dB, capped at A_m = 30.
  EXPECT_EQ(e.horizontal_dB(180.0), -30.0);
  EXPECT_EQ(e.horizontal_dB(-120.0), -30.0);  // 12 (120 / 65)^2 = 40.9 > 30
}

TEST(ElementPattern, VerticalCapsAtSidelobeLevel) {
  AntennaConfig narrow;
  narrow.vertical_beamwidth_deg = 10.0;
  narrow.vertical_sidelobe_dB = 20.0;
  const ElementPattern e{narrow};
  EXPECT_DOUBLE_EQ(e.vertical_dB(100.0), -12.0);  // 12 (10 / 10)^2
  EXPECT_EQ(e.vertical_dB(120.0), -20.0);         // 12 (30 / 10)^2 = 108 > SLA_v = 20
  EXPECT_EQ(e.vertical_dB(0.0), -20.0);
  EXPECT_EQ(e.sidelobe_dB(), 20.0);
}

TEST(ElementPattern, TotalAttenuationCappedAtFrontBackRatio) {
  const ElementPattern e{AntennaConfig{}};
  // 12 + 12 = 24 dB: under the cap, G = 8 - 24 = -16 dBi.
  EXPECT_DOUBLE_EQ(e.gain_dBi(155.0, 65.0), -16.0);
  // 23.006 + 30 = 53.0 dB: capped at A_m = 30, G = 8 - 30 = -22 dBi.
  EXPECT_EQ(e.gain_dBi(0.0, 180.0), -22.0);
  // 12 (vertical, 65 off) + 12 (90 / 65)^2 = 12 + 23.006 = 35.0 dB: capped though neither
  // part is.
  EXPECT_EQ(e.gain_dBi(155.0, 90.0), 8.0 - 30.0);
  for (double theta = 0.0; theta <= 180.0; theta += 2.5) {
    for (double phi = -180.0; phi <= 180.0; phi += 2.5) {
      ASSERT_GE(e.gain_dBi(theta, phi), 8.0 - 30.0) << theta << " " << phi;
    }
  }
}

TEST(ElementPattern, CoefficientsFromBeamwidths) {
  const ElementPattern e{AntennaConfig{}};
  EXPECT_DOUBLE_EQ(e.vertical_coefficient(), 12.0 / 4225.0);  // 12 / 65^2
  EXPECT_DOUBLE_EQ(e.horizontal_coefficient(), 12.0 / 4225.0);
  EXPECT_EQ(e.front_back_dB(), 30.0);
}

}  // namespace
}  // namespace skylink
