// getTelemetry: one short line a client can poll ten or more times a second to plot from.
#include <string>

#include "robot_core/robot.hpp"

namespace robot {

namespace {

std::string g(double v) { return fmt_digits(v, 4); }

}  // namespace

// T_MS SET_L SPEED_L DUTY_L SET_R SPEED_R DUTY_R XTRACK_M BATTERY_V STATE
std::string Robot::telemetry() const {
    const bool following = mode_ == Mode::Auto && state_ == State::Driving;
    return std::to_string(clock_.now_us() / 1000) + " " + g(left_.setpoint()) + " " + g(left_.speed()) + " " +
           g(left_.duty()) + " " + g(right_.setpoint()) + " " + g(right_.speed()) + " " + g(right_.duty()) +
           " " + g(following ? follower_.cross_track(odom_.pose()) : 0.0) + " " +
           (battery_.known() ? g(battery_.volts()) : std::string("nan")) + " " + to_string(state_);
}

}  // namespace robot
