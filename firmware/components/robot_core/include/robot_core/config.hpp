// Robot parameters: one struct, filled from Kconfig on the target and from flags on the host.
// The defaults describe the thesis robot (1:50 gear motors, 14-pulse Hall encoders on the
// motor shaft, channel A only, L298N driven by inverted LEDC PWM at 5 kHz and 13 bit).
#pragma once

#include <cstddef>
#include <cstdint>

namespace robot {

// Full-scale LEDC duty at 13 bit, as the thesis clamped it (0..8192).
constexpr double kPwmFullScale = 8192.0;

// Gains of the wheel-speed PID: output in percent of full PWM duty, error in wheel rad/s.
struct PidGains {
    double kp = 0.0;   // percent per rad/s
    double ki = 0.0;   // percent per rad/s per second
    double kd = 0.0;   // percent per rad/s per second of change (on the measurement)

    // The thesis's controller was incremental on raw 13-bit counts, on motor-shaft rad/s,
    // every period: duty += P*e + I*e*dt + D*(e - e_prev)/dt. Summed up, that is a
    // positional PID with kp = D/dt, ki = (P + I*dt)/dt and no derivative, in counts per
    // motor rad/s. A wheel rad/s is 1/gear_ratio motor rad/s, so both scale by that.
    static PidGains from_thesis(double P, double I, double D, double period_s, double gear_ratio) {
        const double scale = 100.0 / kPwmFullScale / gear_ratio;  // percent per wheel rad/s
        return {D / period_s * scale, (P + I * period_s) / period_s * scale, 0.0};
    }
};

struct RobotConfig {
    double gear_ratio = 0.02;            // wheel turns per motor turn (thesis GEAR_RATIO, 1:50)
    int32_t encoder_pulses = 14;         // Hall pulses per motor turn on channel A (thesis: 14)
    // The thesis gains (P=8, I=0.1, D=0.1 on motor rad/s), converted exactly.
    PidGains pid = PidGains::from_thesis(8.0, 0.1, 0.1, 0.1, 0.02);
    bool pwm_invert = true;              // thesis output_invert = 1 on all four channels
    bool left_reversed = false;          // left motor: forward PWM on IN2 instead of IN1
    bool right_reversed = false;         // right motor: forward PWM on IN4 instead of IN3
    bool feedforward = false;            // add the open-loop duty for the setpoint (thesis: no)
    double wheel_radius_left_m = 0.032;  // thesis: 6.4 cm tyre; the two are calibrated apart
    double wheel_radius_right_m = 0.032; // (UMBmark, docs/CALIBRATION.md)
    double track_width_m = 0.15;         // distance between the wheels
    double max_wheel_speed = 15.0;       // rad/s; every setpoint is clamped to this
    double max_wheel_accel = 30.0;       // rad/s^2; setpoints ramp (0: no limit)
    double static_duty = 0.054;          // feedforward: duty that just overcomes friction
    double full_duty_speed = 22.4;       // feedforward: wheel rad/s at full duty, no load
    double deadband = 0.02;              // wheel rad/s (1 motor rad/s, as the thesis): "stop"
    uint32_t period_ms = 100;            // control period
    uint32_t watchdog_periods = 3;       // motors stop when the control step is this late
    uint32_t deadman_ms = 500;           // manual motion stops this long after the last command
    double default_manual_speed = 6.0;   // thesis _maxWheelSpeed (rad/s); manual drives at 0.8x
    double manual_share = 0.8;           // thesis: forward/turn commands use 0.8 of that speed
    double follower_speed = 0.25;        // m/s cruise speed in auto mode
    double follower_turn_rate = 1.5;     // rad/s turning on the spot (and the relative turns)
    double follower_max_yaw = 3.0;       // rad/s: the most the follower steers while driving
    double waypoint_tolerance = 0.04;    // m: an intermediate waypoint counts as passed
    double goal_tolerance = 0.01;        // m: the last waypoint counts as reached
    // Fault detection (fault_detector.hpp): a wheel driven at fault_duty or more with no
    // pulse for fault_ms has a dead encoder (or is stalled); one faster than its setpoint
    // by runaway_margin for fault_ms runs away; one turning the wrong way by reverse_speed
    // for fault_ms (only a two-channel encoder can tell) is reversed.
    double fault_duty = 0.4;
    uint32_t fault_ms = 500;
    double runaway_margin = 4.0;         // wheel rad/s
    double reverse_speed = 1.0;          // wheel rad/s
    double fix_gain = 0.1;               // share of each pose fix taken into the pose
    double correction_gain = 0.5;        // share of each correctPose (the laptop's localizer)
    std::uint16_t port = 3333;
    int max_clients = 4;
    std::size_t max_line = 256;          // bytes per request line, newline excluded
    std::size_t max_waypoints = 512;
    uint32_t idle_evict_ms = 10000;      // a full server evicts a client silent this long
    uint32_t auth_timeout_ms = 5000;     // with a key: a connection not authenticated this long closes
    uint32_t seed_pause_ms = 30;         // an unterminated chunk followed by this much silence
    uint32_t seed_first_pause_ms = 500;  // ...and before a connection's first seed command this much

    // Encoder counts per wheel turn (thesis TICKS_PER_ROTATION_LARGE = 14 / 0.02 = 700).
    double ticks_per_rev() const { return encoder_pulses / gear_ratio; }
    // The pack: the thesis's 4S Li-ion (16.8 V full). At battery_low_v auto mode refuses
    // to start; at battery_cutoff_v the motors stop. Readings are averaged over
    // battery_samples control periods; a level is left only battery_hysteresis_v above it.
    int battery_cells = 4;
    double battery_low_v = 13.6;          // 3.4 V a cell
    double battery_cutoff_v = 12.8;       // 3.2 V a cell
    double battery_hysteresis_v = 0.2;
    int battery_samples = 10;
};

}  // namespace robot
