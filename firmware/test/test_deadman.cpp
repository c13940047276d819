#include <gtest/gtest.h>

#include "fixture.hpp"

TEST(Deadman, MotionStopsAfterTimeoutNotBefore) {
    SimRobot r;
    ASSERT_EQ(r.cmd("forward"), "ok");
    r.run_ms(400);
    EXPECT_EQ(r.bot.state(), robot::State::Driving);
    EXPECT_GT(r.bot.left().target(), 0.0);
    r.run_ms(200);  // 600 ms since the command, deadman is 500
    EXPECT_EQ(r.bot.state(), robot::State::Stopped);
    EXPECT_EQ(r.bot.left().target(), 0.0);
    EXPECT_EQ(r.bot.left().duty(), 0.0);
}

TEST(Deadman, RepeatedCommandsKeepItArmed) {
    SimRobot r;
    for (int i = 0; i < 10; ++i) {
        ASSERT_EQ(r.cmd("forward"), "ok");
        r.run_ms(300);
        EXPECT_EQ(r.bot.state(), robot::State::Driving) << i;
    }
}

TEST(Deadman, ZeroTurnsItOffAndSetDeadmanChangesIt) {
    SimRobot r;
    r.cmd("setDeadman 0");
    r.cmd("turnLeft");
    r.run_ms(5000);
    EXPECT_EQ(r.bot.state(), robot::State::Driving);
    r.cmd("setDeadman 1000");
    r.cmd("turnRight");
    r.run_ms(800);
    EXPECT_EQ(r.bot.state(), robot::State::Driving);
    r.run_ms(400);
    EXPECT_EQ(r.bot.state(), robot::State::Stopped);
}

TEST(Deadman, DisconnectOfTheDrivingClientStops) {
    SimRobot r;
    r.cmd("setDeadman 0");
    r.cmd("forward", 3);
    r.bot.client_disconnected(4);  // another client leaving changes nothing
    EXPECT_EQ(r.bot.state(), robot::State::Driving);
    r.bot.client_disconnected(3);
    EXPECT_EQ(r.bot.state(), robot::State::Stopped);
    EXPECT_EQ(r.bot.left().target(), 0.0);
}

TEST(Deadman, ModeChangeStopsAndResets) {
    SimRobot r;
    r.cmd("setDeadman 0");
    r.cmd("forward");
    r.run_ms(500);
    r.cmd("setMode auto");
    EXPECT_EQ(r.bot.state(), robot::State::Idle);
    EXPECT_EQ(r.bot.left().target(), 0.0);
}
