// A robot on simulated hardware with a fake clock that the test advances.
#pragma once

#include <initializer_list>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "robot_core/robot.hpp"
#include "sim_hal.hpp"

struct SimRobot {
    robot::RobotConfig cfg;
    uint32_t seed_ = 7;
    // ideal wheels: the units test the core; robot-sim's uncalibrated wheels are its own default
    sim::SimWorld world{cfg, sim::MotorParams{}, seed_, sim::WheelErrors::none()};
    robot::Robot bot{cfg, world.left_motor, world.right_motor, world.left_encoder,
                     world.right_encoder, world.clock};

    SimRobot() {
        bot.set_pose_hook([this](const robot::Pose& p) { world.set_true_pose(p); });
    }
    std::string cmd(const std::string& line, int client = 1) { return bot.handle(client, line).text; }
    // A script of requests, each with the reply it must get, in order.
    void expect(std::initializer_list<std::pair<const char*, std::string>> script) {
        for (const auto& [line, reply] : script) EXPECT_EQ(cmd(line), reply) << line;
    }
    // Run the control loop for the given simulated time.
    void run_ms(int ms) {
        for (int t = 0; t < ms; t += static_cast<int>(cfg.period_ms)) {
            world.advance(cfg.period_ms * 1000ull);
            bot.control_step();
        }
    }
};
