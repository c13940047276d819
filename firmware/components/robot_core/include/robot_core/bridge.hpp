// What one motor's two L298N inputs carry for a signed duty: the LEDC duty of each channel
// and whether the channels are inverted. The ESP layer writes these values as they are;
// robot-sim turns them back into a motor voltage. Defaults are the thesis's wiring.
#pragma once

#include <cstdint>

namespace robot {

struct BridgeConfig {
    bool invert = true;     // thesis output_invert = 1: duty 0 holds the input high
    bool reversed = false;  // swap the inputs' roles (a motor wired or mounted the other way)
};

struct BridgeDuty {
    uint32_t in1 = 0;       // LEDC duty of the IN1 channel, 0..8192
    uint32_t in2 = 0;       // LEDC duty of the IN2 channel, 0..8192
    bool invert = true;     // both channels' output_invert

    // Share of each PWM period that the input is at logic high (what a scope shows).
    double high_in1() const;
    double high_in2() const;
};

// duty in -1..1 (clamped); positive drives the wheel forward. Forward puts the PWM on IN1,
// backward on IN2 (swapped when reversed); the other input gets duty 0.
BridgeDuty bridge_duty(double duty, const BridgeConfig& cfg);

// Average voltage across the motor (OUT1 - OUT2) for a bridge supply of supply_v volts.
double bridge_voltage(const BridgeDuty& d, double supply_v);

}  // namespace robot
