// The only ways the core reaches hardware: a motor output, an encoder count and a clock.
#pragma once

#include <cstddef>
#include <cstdint>

namespace robot {

class MotorOutput {
public:
    virtual ~MotorOutput() = default;
    // duty in -1..1; the sign is the direction (which H-bridge input carries the PWM)
    virtual void set_duty(double duty) = 0;
};

class Encoder {
public:
    virtual ~Encoder() = default;
    // accumulated signed count since start; the core only ever takes differences
    virtual int64_t count() = 0;
    // The direction the wheel is being driven in (+1 or -1), for encoders that cannot tell.
    virtual void direction_hint(int /*sign*/) {}
    // Whether the count's sign is measured (two channels) rather than taken from the hint.
    virtual bool knows_direction() const { return true; }
};

// A raw edge counter on one encoder channel: it counts, it cannot tell the direction.
class PulseCounter {
public:
    virtual ~PulseCounter() = default;
    virtual int64_t pulses() = 0;  // edges since start, never decreasing
};

class Clock {
public:
    virtual ~Clock() = default;
    virtual uint64_t now_us() = 0;
};

// A serial port's receive side (the lidar's UART): what has arrived since the last read.
class ByteSource {
public:
    virtual ~ByteSource() = default;
    // Up to max bytes into out, without waiting; how many.
    virtual std::size_t read(uint8_t* out, std::size_t max) = 0;
};

// A rate gyro's z axis (an I2C IMU such as the MPU-6050): the yaw rate since the last read,
// rad/s towards +theta (clockwise seen from above: a chip face up reads the negative of its
// z). False when there is no new reading.
class RateGyro {
public:
    virtual ~RateGyro() = default;
    virtual bool rate(double& rad_s) = 0;
};

// An absolute pose source: a camera, beacons or robot-sim's true pose. Optional; without one
// the pose is odometry alone and drifts with the distance driven.
class PositionFix {
public:
    virtual ~PositionFix() = default;
    // True, with the pose (map frame: metres, radians), when a new fix has come since the last call.
    virtual bool take(uint64_t now_us, double& x, double& y, double& theta) = 0;
};

}  // namespace robot
