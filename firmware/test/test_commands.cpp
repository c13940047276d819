#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <set>

#include <string>

#include "fixture.hpp"

TEST(Commands, SeedCommands) {
    SimRobot r;
    EXPECT_EQ(r.cmd("ping"), "pong");
    EXPECT_EQ(r.cmd("getRadialEngineSpeed"), "0.000000 0.000000");
    EXPECT_EQ(r.cmd("setMode manual"), "ok");
    EXPECT_EQ(r.cmd("setWheelRadialSpeed 5"), "ok");
    for (const char* c : {"forward", "backwards", "turnLeft", "turnRight", "noMovment", "stop"})
        EXPECT_EQ(r.cmd(c), "ok") << c;
    auto close = r.bot.handle(1, "close");
    EXPECT_EQ(close.text, "ok");
    EXPECT_TRUE(close.close);
}

TEST(Commands, AddedCommands) {
    SimRobot r;
    r.expect({
        {"setPose 1.5 -2 0.25", "ok"},
        {"getPose", "1.500000 -2.000000 0.250000"},
        {"setSpeed 1 -1", "ok"},
        {"setDeadman 0", "ok"},
        {"path clear", "ok"},
        {"path add 0.5 0.5", "ok"},
        {"setMode auto", "ok"},
        {"path start", "ok"},
    });
    const std::string st = r.cmd("getStatus");
    for (const char* key : {"mode=auto", "state=driving", "wp=0", "wps=1", "deadman=0"})
        EXPECT_NE(st.find(key), std::string::npos) << key << " in " << st;
    EXPECT_NE(r.cmd("help").find("setSpeed"), std::string::npos);
}

TEST(Commands, EveryErrorClass) {
    SimRobot r;
    r.expect({
        {"fly", "error unknown command: fly"},
        {"", "error empty line"},
        {"   ", "error empty line"},
        {"ping now", "error wrong number of arguments: ping takes 0"},
        {"setSpeed 1", "error wrong number of arguments: setSpeed takes 2"},
        {"path add 1", "error wrong number of arguments: path add takes 2"},
        {"setSpeed 1 abc", "error bad number: abc"},
        {"setSpeed 1 2x", "error bad number: 2x"},
        {"setSpeed nan 1", "error bad number: nan"},
        {"setSpeed inf 1", "error bad number: inf"},
        {"setSpeed 1e999 1", "error bad number: 1e999"},
        {"setSpeed 0x10 1", "error bad number: 0x10"},
    });
    for (const char* line : {"setWheelRadialSpeed -1", "setDeadman 1.5", "setDeadman -1", "setMode fast",
                             "setPose 1e9 0 0"})
        EXPECT_EQ(r.cmd(line).rfind("error out of range", 0), 0u) << line;
    r.expect({
        {"path start", "error wrong mode: path start needs setMode auto"},
        {"setMode auto", "ok"},
        {"path start", "error empty path: add waypoints first"},
        {"forward", "error wrong mode: manual drive needs setMode manual"},
        {"setSpeed 1 1", "error wrong mode: manual drive needs setMode manual"},
    });
}

TEST(Commands, SpeedsAreClamped) {
    SimRobot r;
    EXPECT_EQ(r.cmd("setSpeed 1000 -1000"), "ok");
    EXPECT_DOUBLE_EQ(r.bot.left().target(), r.cfg.max_wheel_speed);
    EXPECT_DOUBLE_EQ(r.bot.right().target(), -r.cfg.max_wheel_speed);
    EXPECT_EQ(r.cmd("setWheelRadialSpeed 99"), "ok");
    EXPECT_EQ(r.cmd("forward"), "ok");  // the thesis: manual commands at 0.8 of the setting
    EXPECT_DOUBLE_EQ(r.bot.left().target(), r.cfg.manual_share * r.cfg.max_wheel_speed);
}

TEST(Commands, RadialEngineSpeedIsTheMotorShaftAndWheelSpeedTheWheel) {
    SimRobot r;
    r.cmd("setDeadman 0");
    r.cmd("setSpeed 5 -3");
    r.run_ms(2000);
    double ml, mr, wl, wr;
    ASSERT_EQ(std::sscanf(r.cmd("getRadialEngineSpeed").c_str(), "%lf %lf", &mr, &ml), 2);  // 22/21 first
    ASSERT_EQ(std::sscanf(r.cmd("getWheelSpeed").c_str(), "%lf %lf", &wl, &wr), 2);
    EXPECT_NEAR(wl, 5.0, 0.3);
    EXPECT_NEAR(wr, -3.0, 0.3);
    EXPECT_NEAR(ml, wl * 50, 1e-3);  // 1:50
    EXPECT_NEAR(mr, wr * 50, 1e-3);
}

TEST(Commands, RelativeMovesQueueWithWaypointsAndRunOnStart) {
    SimRobot r;
    r.cmd("setPose 0 0 0");
    EXPECT_EQ(r.cmd("addForwardPath 30"), "error wrong mode: addForwardPath needs setMode auto");
    r.cmd("setMode auto");
    EXPECT_EQ(r.cmd("addForwardPath 30"), "ok");      // to (0.3, 0)
    EXPECT_EQ(r.cmd("addTurnLeftPath 90"), "ok");     // facing -y
    EXPECT_EQ(r.cmd("addForwardPath 20"), "ok");      // to (0.3, -0.2)
    EXPECT_EQ(r.cmd("path add 0.5 -0.2"), "ok");      // then a waypoint
    EXPECT_EQ(r.cmd("addBackwardPath 10"), "ok");     // back along the heading it arrived with
    EXPECT_EQ(r.cmd("addTurnRightPath -5"), "error out of range: addTurnRightPath takes 0..3600 degrees");
    EXPECT_EQ(r.cmd("addForwardPath nan"), "error bad number: nan");
    EXPECT_NE(r.cmd("getStatus").find("wp=0 wps=5"), std::string::npos);
    EXPECT_EQ(r.cmd("start"), "ok");  // the thesis's start: an alias of path start
    int ms = 0;
    while (r.bot.state() == robot::State::Driving && ms < 60000) { r.run_ms(100); ms += 100; }
    ASSERT_EQ(r.bot.state(), robot::State::Arrived) << r.cmd("getStatus");
    const auto& p = r.bot.pose();
    EXPECT_NEAR(p.x, 0.4, 0.03);
    EXPECT_NEAR(p.y, -0.2, 0.03);
    EXPECT_NE(r.cmd("getStatus").find("wp=5 wps=5"), std::string::npos);
}

TEST(Commands, StopDropsThePathInAnyMode) {
    SimRobot r;
    r.cmd("setMode auto");
    r.cmd("path add 1 0");
    r.cmd("path start");
    r.run_ms(500);
    EXPECT_EQ(r.bot.state(), robot::State::Driving);
    EXPECT_EQ(r.cmd("stop"), "ok");
    EXPECT_EQ(r.bot.state(), robot::State::Stopped);
    EXPECT_NE(r.cmd("getStatus").find("wps=0"), std::string::npos);
    EXPECT_EQ(r.cmd("path start"), "error empty path: add waypoints first");
}

TEST(Commands, ManualWheelSpeedsFollowTheSetpoint) {
    SimRobot r;
    r.cmd("setDeadman 0");
    r.cmd("setSpeed 8 -4");
    r.run_ms(1500);  // feedforward gets close at once
    EXPECT_NEAR(r.bot.left().speed(), 8.0, 8.0 * 0.15);
    EXPECT_NEAR(r.bot.right().speed(), -4.0, 4.0 * 0.15);
    r.run_ms(30000);  // the seed's gains are mostly integral and slow: about 6 s to settle
    EXPECT_NEAR(r.bot.left().speed(), 8.0, 0.3);
    EXPECT_NEAR(r.bot.right().speed(), -4.0, 0.3);
}

// getStatus reports the setpoints the wheel PIDs chase (set_left, set_right): ramped
// towards the target, so a plot of speed against setpoint shows the controller's work.
TEST(Commands, StatusReportsSetpoints) {
    SimRobot r;
    auto field = [&](const std::string& key) {
        const std::string st = r.cmd("getStatus");
        const auto at = st.find(" " + key + "=");
        EXPECT_NE(at, std::string::npos) << key << " in " << st;
        return std::stod(st.substr(at + key.size() + 2));
    };
    EXPECT_DOUBLE_EQ(field("set_left"), 0.0);
    EXPECT_EQ(r.cmd("setDeadman 0"), "ok");
    EXPECT_EQ(r.cmd("setSpeed 4 -4"), "ok");
    r.run_ms(100);
    const double early = field("set_left");
    EXPECT_GT(early, 0.0);
    EXPECT_LT(field("set_right"), 0.0);
    r.run_ms(3000);
    EXPECT_GT(field("set_left"), early);
    EXPECT_NEAR(field("set_left"), 4.0, 1e-6);
    EXPECT_NEAR(field("set_right"), -4.0, 1e-6);
}

// The table is the command set: every row is in help, its argument count is enforced, and it
// is served (a new command is one row in command_table.cpp, and this test covers it).
TEST(Commands, EveryRowOfTheTableIsHelpedCheckedAndServed) {
    SimRobot r;
    const std::string help = r.cmd("help");
    std::set<std::string_view> names;
    for (const robot::Command& c : robot::command_table()) {
        EXPECT_TRUE(names.insert(c.name).second) << "twice: " << c.name;
        EXPECT_NE(help.find(" " + std::string(c.usage)), std::string::npos) << c.usage << " in " << help;
        EXPECT_EQ(robot::find_command(c.name), &c);
        if (c.run == nullptr) {  // hello and auth: the server's gate answers them
            EXPECT_EQ(r.cmd(std::string(c.name)).rfind("error unknown command", 0), 0u) << c.name;
            continue;
        }
        if (c.args != robot::kAnyArgs) {
            std::string line(c.name);
            for (int i = 0; i <= c.args; ++i) line += " 1";
            EXPECT_EQ(r.cmd(line), "error wrong number of arguments: " + std::string(c.name) + " takes " +
                                       std::to_string(c.args)) << line;
        }
        if (c.name == "close" || c.name == "selfTest") continue;  // these act: checked elsewhere
        std::string line(c.name);
        for (int i = 0; i < std::max(c.args, 0); ++i) line += " 1";
        EXPECT_EQ(r.cmd(line).rfind("error unknown command", 0), std::string::npos) << line;
    }
    EXPECT_EQ(robot::find_command("setPose")->args, 3);
    EXPECT_EQ(robot::find_command("path")->args, robot::kAnyArgs);  // counted by its handler
    EXPECT_EQ(robot::find_command("fly"), nullptr);
}
