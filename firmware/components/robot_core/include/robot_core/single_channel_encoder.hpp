// An encoder with channel A only, as on the thesis robot: pulses count up whichever way the
// wheel turns, one per pulse (the thesis counted falling edges: 14 a motor turn, 700 a wheel
// turn), and the direction is the one the wheel is being driven in, as the thesis took it
// from the set speed's sign. The wheel's acceleration limit keeps that sign close to the
// real one: a reversal then takes several periods instead of a few milliseconds.
#pragma once

#include <cstdint>

#include "robot_core/hal.hpp"

namespace robot {

class SingleChannelEncoder : public Encoder {
public:
    explicit SingleChannelEncoder(PulseCounter& counter) : counter_(counter), last_(counter.pulses()) {}

    int64_t count() override {
        const int64_t now = counter_.pulses();
        total_ += sign_ * (now - last_);
        last_ = now;
        return total_;
    }
    bool knows_direction() const override { return false; }
    // Pulses counted so far belong to the old direction; later ones to the new.
    void direction_hint(int sign) override {
        if (sign == 0 || (sign > 0) == (sign_ > 0)) return;
        count();
        sign_ = sign > 0 ? 1 : -1;
    }

private:
    PulseCounter& counter_;
    int64_t last_;
    int64_t total_ = 0;
    int sign_ = 1;
};

}  // namespace robot
