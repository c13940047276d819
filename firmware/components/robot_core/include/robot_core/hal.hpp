// The only ways the core reaches hardware: a motor output, an encoder count and a clock.
#pragma once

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
};

class Clock {
public:
    virtual ~Clock() = default;
    virtual uint64_t now_us() = 0;
};

}  // namespace robot
