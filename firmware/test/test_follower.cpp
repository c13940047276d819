#include <gtest/gtest.h>

#include <cmath>

#include "fixture.hpp"

TEST(Follower, SquarePathEndsWithinTolerance) {
    SimRobot r;
    r.cmd("setPose 0 0 0");
    r.cmd("setMode auto");
    for (const char* wp : {"path add 0.5 0", "path add 0.5 0.5", "path add 0 0.5", "path add 0 0"})
        ASSERT_EQ(r.cmd(wp), "ok");
    ASSERT_EQ(r.cmd("path start"), "ok");
    int ms = 0;
    while (r.bot.state() == robot::State::Driving && ms < 60000) {
        r.run_ms(100);
        ms += 100;
    }
    ASSERT_EQ(r.bot.state(), robot::State::Arrived) << r.bot.status();
    const auto& odo = r.bot.pose();
    EXPECT_LT(std::hypot(odo.x, odo.y), r.cfg.goal_tolerance + 0.01);
    const auto& truth = r.world.true_pose();
    EXPECT_LT(std::hypot(truth.x, truth.y), 0.05);
    EXPECT_NE(r.cmd("getStatus").find("wp=4 wps=4"), std::string::npos);
    // stopped: the wheels come to rest
    r.run_ms(1000);
    EXPECT_NEAR(r.bot.left().speed(), 0.0, 0.05);
}

TEST(Follower, ReportsProgressAndSlowsForTheLastWaypoint) {
    robot::Follower f;
    f.set_path({{1.0, 0.0}, {2.0, 0.0}});
    auto far = f.step({0, 0, 0});
    EXPECT_NEAR(far.v, f.params().cruise, 1e-9);
    EXPECT_EQ(f.index(), 0u);
    f.step({0.99, 0, 0});
    EXPECT_EQ(f.index(), 1u);
    auto near = f.step({1.95, 0, 0});
    EXPECT_LT(near.v, f.params().cruise / 2);
    auto turn = f.step({1.0, 0.0, 3.0});  // facing away: turn in place
    EXPECT_EQ(turn.v, 0.0);
    EXPECT_NE(turn.w, 0.0);
}
