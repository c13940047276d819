#include <gtest/gtest.h>

#include <cmath>

#include "robot_core/kinematics.hpp"
#include "robot_core/odometry.hpp"

using robot::integrate_arc;
using robot::kPi;
using robot::Odometry;
using robot::Pose;

TEST(Odometry, StraightLine) {
    Odometry o(0.032, 0.15, 1000);
    for (int i = 0; i < 10; ++i) o.update(100, 100);  // one wheel revolution
    EXPECT_NEAR(o.pose().x, 2 * kPi * 0.032, 1e-9);
    EXPECT_NEAR(o.pose().y, 0.0, 1e-12);
    EXPECT_NEAR(o.pose().theta, 0.0, 1e-12);
}

TEST(Odometry, ArcIsExactWhateverTheStepSize) {
    // A quarter circle of radius 0.5 m (centre of the robot), left wheel on the outside.
    const double b = 0.15, R = 0.5, quarter = kPi / 2;
    const double dl = (R + b / 2) * quarter, dr = (R - b / 2) * quarter;
    Pose one = integrate_arc({}, dl, dr, b);
    Pose many{};
    for (int i = 0; i < 1000; ++i) many = integrate_arc(many, dl / 1000, dr / 1000, b);
    // heading turned towards +y; the robot ends at (R, R) from the start
    EXPECT_NEAR(one.theta, quarter, 1e-12);
    EXPECT_NEAR(one.x, R, 1e-12);
    EXPECT_NEAR(one.y, R, 1e-12);
    EXPECT_NEAR(many.x, one.x, 1e-9);
    EXPECT_NEAR(many.y, one.y, 1e-9);
}

TEST(Odometry, SpinInPlaceAndHeadingNormalised) {
    Odometry o(0.032, 0.15, 1000);
    // wheels in opposite directions: a full turn of the robot needs pi*b of travel per wheel
    const double ticks_per_m = 1000 / (2 * kPi * 0.032);
    const long per_turn = std::lround(kPi * 0.15 * ticks_per_m);
    for (int i = 0; i < 3; ++i) o.update(-per_turn / 2, per_turn / 2);  // 1.5 turns left
    EXPECT_NEAR(o.pose().x, 0.0, 1e-9);
    EXPECT_NEAR(o.pose().y, 0.0, 1e-9);
    EXPECT_LE(std::fabs(o.pose().theta), kPi);
    EXPECT_NEAR(std::fabs(o.pose().theta), kPi, 0.01);
}

TEST(Kinematics, RoundTripAndLimit) {
    robot::DiffDrive d{0.032, 0.032, 0.15};
    auto s = d.to_wheels({0.2, 1.0});
    auto t = d.to_twist(s);
    EXPECT_NEAR(t.v, 0.2, 1e-12);
    EXPECT_NEAR(t.w, 1.0, 1e-12);
    EXPECT_GT(s.left, s.right);  // positive yaw rate (towards +y) means the left wheel is faster
    auto lim = robot::limit({20, 10}, 15);
    EXPECT_DOUBLE_EQ(lim.left, 15);
    EXPECT_DOUBLE_EQ(lim.right, 7.5);
    EXPECT_NEAR(std::fabs(robot::normalize_angle(3 * kPi)), kPi, 1e-9);
    EXPECT_NEAR(robot::normalize_angle(-0.5), -0.5, 1e-12);
}
