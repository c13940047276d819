// Robot parameters: one struct, filled from Kconfig on the target and from flags on the host.
#pragma once

#include <cstdint>

namespace robot {

// Gains of the wheel-speed PID: output in percent of full PWM duty, error in rad/s.
struct PidGains {
    double kp = 0.0;   // percent per rad/s
    double ki = 0.0;   // percent per rad/s per second
    double kd = 0.0;   // percent per rad/s per second of change (on the measurement)

    // The seed's controller was incremental on raw 13-bit counts (0..8191) every period:
    // duty += P*e + I*e*dt + D*(e - e_prev)/dt. Summed up, that is a positional PID with
    // kp = D/dt, ki = (P + I*dt)/dt and no derivative, in counts; here in percent.
    static PidGains from_seed(double P, double I, double D, double period_s) {
        constexpr double kPercentPerCount = 100.0 / 8191.0;
        return {D / period_s * kPercentPerCount, (P + I * period_s) / period_s * kPercentPerCount,
                0.0};
    }
};

struct RobotConfig {
    PidGains pid = PidGains::from_seed(8.0, 0.1, 0.1, 0.1);  // seed: P=8, I=0.1, D=0.1
    double wheel_radius_m = 0.032;       // seed: 3.2 cm
    double track_width_m = 0.15;         // distance between the wheels
    int32_t ticks_per_rev = 1320;        // encoder counts per wheel revolution (quadrature)
    double max_wheel_speed = 15.0;       // rad/s; every setpoint is clamped to this
    double static_duty = 0.08;           // duty that just overcomes friction (feedforward)
    double deadband = 0.05;              // rad/s: smaller setpoints mean "stop"
    uint32_t period_ms = 100;            // control period
    uint32_t deadman_ms = 500;           // manual motion stops this long after the last command
    double default_manual_speed = 6.0;   // rad/s for forward/backwards/turn commands
    double follower_speed = 0.25;        // m/s cruise speed in auto mode
    double waypoint_tolerance = 0.04;    // m: an intermediate waypoint counts as passed
    double goal_tolerance = 0.015;       // m: the last waypoint counts as reached
    std::uint16_t port = 3333;
    int max_clients = 4;
    std::size_t max_line = 256;          // bytes per request line, newline excluded
    std::size_t max_waypoints = 512;
};

}  // namespace robot
