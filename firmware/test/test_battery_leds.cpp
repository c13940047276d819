// The battery monitor, the status-LED patterns, and both inside the robot on a simulated pack.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "fixture.hpp"
#include "robot_core/battery.hpp"
#include "robot_core/status_leds.hpp"

using robot::Battery;
using robot::BatteryLevel;
using robot::LedPattern;

TEST(Battery, AveragesAndPercent) {
    robot::RobotConfig cfg;
    Battery b(cfg);
    EXPECT_FALSE(b.known());
    EXPECT_EQ(b.level(), BatteryLevel::Unknown);
    for (int i = 0; i < 5; ++i) b.sample(16.0);
    for (int i = 0; i < 5; ++i) b.sample(15.0);
    EXPECT_DOUBLE_EQ(b.volts(), 15.5);
    b.sample(std::numeric_limits<double>::quiet_NaN());  // ignored
    b.sample(-3);
    EXPECT_DOUBLE_EQ(b.volts(), 15.5);
    EXPECT_DOUBLE_EQ(robot::cell_percent(4.2), 100.0);
    EXPECT_DOUBLE_EQ(robot::cell_percent(3.2), 0.0);
    EXPECT_DOUBLE_EQ(robot::cell_percent(3.75), 42.5);
}

TEST(Battery, LevelsWithHysteresisAndALatchingCutoff) {
    robot::RobotConfig cfg;
    cfg.battery_samples = 1;
    Battery b(cfg);
    b.sample(14.0);
    EXPECT_EQ(b.level(), BatteryLevel::Ok);
    b.sample(13.6);
    EXPECT_EQ(b.level(), BatteryLevel::Low);
    b.sample(13.7);  // within the hysteresis
    EXPECT_EQ(b.level(), BatteryLevel::Low);
    b.sample(13.9);
    EXPECT_EQ(b.level(), BatteryLevel::Ok);
    b.sample(12.7);
    EXPECT_EQ(b.level(), BatteryLevel::Cutoff);
    b.sample(13.5);  // recovered after the motors stopped: still cut off
    EXPECT_EQ(b.level(), BatteryLevel::Cutoff);
    b.sample(13.9);  // charged
    EXPECT_EQ(b.level(), BatteryLevel::Ok);
}

TEST(StatusLeds, EveryStateHasItsOwnPattern) {
    using robot::Mode;
    using robot::State;
    robot::LedInputs in;
    in.mode = Mode::Manual;
    in.state = State::Idle;
    std::set<LedPattern> seen;
    auto pick = [&](auto change) {
        robot::LedInputs x = in;
        change(x);
        const LedPattern p = robot::choose_pattern(x);
        seen.insert(p);
        return p;
    };
    EXPECT_EQ(pick([](auto& x) { x.booting = true; }), LedPattern::Booting);
    EXPECT_EQ(pick([](auto& x) { x.wifi = false; }), LedPattern::NoWifi);
    EXPECT_EQ(pick([](auto&) {}), LedPattern::Waiting);
    EXPECT_EQ(pick([](auto& x) { x.clients = 1; }), LedPattern::Connected);
    EXPECT_EQ(pick([](auto& x) { x.state = State::Driving; }), LedPattern::Manual);
    EXPECT_EQ(pick([](auto& x) { x.state = State::Driving; x.mode = Mode::Auto; }), LedPattern::Auto);
    EXPECT_EQ(pick([](auto& x) { x.state = State::Arrived; }), LedPattern::Arrived);
    EXPECT_EQ(pick([](auto& x) { x.state = State::Stopped; }), LedPattern::Stopped);
    EXPECT_EQ(pick([](auto& x) { x.battery = BatteryLevel::Low; }), LedPattern::LowBattery);
    EXPECT_EQ(pick([](auto& x) { x.battery = BatteryLevel::Cutoff; x.booting = true; }), LedPattern::Cutoff);
    EXPECT_EQ(pick([](auto& x) { x.state = State::Fault; x.wifi = false; }), LedPattern::Fault);
    EXPECT_EQ(seen.size(), 11u);
    // no two patterns look the same over two seconds
    std::set<std::string> looks;
    for (LedPattern p : seen) {
        std::string film;
        for (uint64_t t = 0; t < 2000; t += 50) film += robot::describe(robot::render(p, t), LedPattern::Booting);
        looks.insert(film);
    }
    EXPECT_EQ(looks.size(), seen.size());
}

TEST(StatusLeds, BlinkTimings) {
    EXPECT_EQ(robot::render(LedPattern::Fault, 50)[0].r, 110);
    EXPECT_EQ(robot::render(LedPattern::Fault, 150)[0].r, 0);
    auto chase = [](uint64_t t) { return robot::render(LedPattern::Auto, t); };
    EXPECT_GT(chase(0)[0].g, 0);
    EXPECT_GT(chase(200)[1].g, 0);
    EXPECT_GT(chase(400)[2].g, 0);
    EXPECT_EQ(chase(400)[0].g, 0);
    EXPECT_EQ(robot::describe(robot::render(LedPattern::Cutoff, 0), LedPattern::Cutoff),
              "6e0000 6e0000 6e0000 cutoff");
}

TEST(RobotBattery, LowRefusesAutoAndCutoffStopsTheMotors) {
    SimRobot r;
    r.bot.set_battery_sensor(&r.world.battery);
    r.run_ms(1000);
    EXPECT_EQ(r.cmd("getStatus").find("battery_level=ok") != std::string::npos, true);
    r.world.battery.set_open_circuit(13.4);
    r.run_ms(1500);
    EXPECT_EQ(r.bot.battery().level(), BatteryLevel::Low);
    EXPECT_EQ(r.cmd("setMode auto"), "ok");
    EXPECT_EQ(r.cmd("path add 1 0"), "ok");
    EXPECT_EQ(r.cmd("path start"), "error low battery");
    EXPECT_EQ(r.cmd("setMode manual"), "ok");
    EXPECT_EQ(r.cmd("forward"), "ok");  // manual driving home is still allowed
    r.world.battery.set_open_circuit(12.5);
    r.run_ms(1500);
    EXPECT_EQ(r.bot.battery().level(), BatteryLevel::Cutoff);
    EXPECT_NE(r.bot.state(), robot::State::Driving);
    EXPECT_EQ(r.cmd("forward").rfind("error battery cutoff", 0), 0u);
    EXPECT_EQ(r.bot.led_pattern(), LedPattern::Cutoff);
}

TEST(RobotBattery, ThePackSagsUnderTheMotorsAndDischarges) {
    SimRobot r;
    r.bot.set_battery_sensor(&r.world.battery);
    r.run_ms(500);
    const double rest = r.world.battery.terminal();
    const double charge = r.world.battery.charge();
    EXPECT_EQ(r.cmd("setDeadman 0"), "ok");
    EXPECT_EQ(r.cmd("setSpeed 8 8"), "ok");
    double lowest = rest;
    for (int i = 0; i < 30; ++i) {
        r.run_ms(100);
        lowest = std::min(lowest, r.world.battery.terminal());
    }
    EXPECT_LT(lowest, rest - 0.03);  // sag under the motors' current (about 0.5 A here)
    EXPECT_LT(r.world.battery.charge(), charge);
    EXPECT_EQ(r.cmd("getBattery").find(' ') != std::string::npos, true);
}
