// Tests that take the wheels for a moment and then report (docs/PROTOCOL.md, *Tests*):
// stepTest WHEEL SPEED MS, one wheel's speed loop answering a step, and selfTest, each
// wheel driven slowly forward and back to see that its encoder counts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "robot_core/config.hpp"
#include "robot_core/wheel.hpp"

namespace robot {

class WheelTest {
public:
    virtual ~WheelTest() = default;
    // One control period, in place of the robot's own: measure and command both wheels
    // (their sense() has run). False once the test is over; the robot then stops them.
    virtual bool step(Wheel& left, Wheel& right, double dt) = 0;
    virtual std::string result() const = 0;  // what testResult answers once it is over
    // Whether the speed loop runs (the fault detectors watch it); selfTest drives open-loop.
    virtual bool closed_loop() const { return true; }
};

// One wheel held at a speed (through the setpoint ramp, as driving does), the other at 0;
// one sample a control period: time, setpoint, measured speed, duty.
class StepTest : public WheelTest {
public:
    StepTest(int wheel, double speed, uint32_t ms) : wheel_(wheel), speed_(speed), ms_(ms) {}
    bool step(Wheel& left, Wheel& right, double dt) override;
    std::string result() const override;

    struct Sample {
        double t, setpoint, speed, duty;
    };
    const std::vector<Sample>& samples() const { return samples_; }

private:
    int wheel_;  // 0 left, 1 right
    double speed_;
    uint32_t ms_;
    double t_ = 0.0;
    std::vector<Sample> samples_;
};

// Each wheel in turn: a low open-loop duty forward, a pause, the same backward, a pause.
// Per wheel: the pulses forward and backward, the direction the count went (dir=ok or
// reversed with two channels; channel A only signs its pulses by the drive, so dir=driven),
// and the pulses a motor turn estimated from the no-load speed at that duty.
class SelfTest : public WheelTest {
public:
    explicit SelfTest(const RobotConfig& cfg) : cfg_(cfg) {}
    bool step(Wheel& left, Wheel& right, double dt) override;
    std::string result() const override;
    bool closed_loop() const override { return false; }

    static constexpr double kDuty = 0.3;     // slow: about a third of the top speed
    static constexpr double kDriveS = 0.6;   // each direction
    static constexpr double kPauseS = 0.4;   // the wheel runs down before the next phase

private:
    struct Phase {
        int64_t start = 0;
        int64_t ticks = 0;       // signed, over the drive and its run-down
        double seconds = 0.0;    // driven
    };
    const RobotConfig& cfg_;
    int phase_ = 0;              // 0..3: left fwd, left back, right fwd, right back
    double t_ = 0.0;
    bool started_ = false;
    Phase phases_[4];
    bool measured_[2] = {true, true};  // the wheel's encoder tells the direction itself
};

}  // namespace robot
