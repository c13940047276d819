// The three WS2812B status LEDs: which pattern the robot's state calls for, and the colours
// of each LED at a given time. Portable: the ESP layer writes the colours to the strip,
// robot-sim reports them (simLeds / getLeds).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "robot_core/battery.hpp"

namespace robot {

enum class Mode;
enum class State;

enum class LedPattern {
    Booting,    // white, steady
    NoWifi,     // magenta, slow blink (1 s on, 1 s off)
    Waiting,    // blue, slow pulse: one LED after another, 400 ms each (no client)
    Connected,  // blue, steady (a client, nothing moving)
    Manual,     // cyan, steady
    Auto,       // green, chase: one LED after another, 200 ms each
    Arrived,    // green, steady
    Stopped,    // amber, double flash every second (deadman, lost client, stop)
    LowBattery, // orange, blink 2 Hz on all three (auto refuses to start)
    Cutoff,     // red, steady (the pack is protected: no motion)
    Fault,      // red, fast blink 5 Hz (the motor watchdog stopped the motors)
};

struct Rgb {
    uint8_t r = 0, g = 0, b = 0;
    bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};
using LedFrame = std::array<Rgb, 3>;

struct LedInputs {
    bool booting = false;
    bool wifi = true;
    int clients = 0;
    Mode mode{};
    State state{};
    BatteryLevel battery = BatteryLevel::Unknown;
};

const char* to_string(LedPattern p);
LedPattern choose_pattern(const LedInputs& in);
LedFrame render(LedPattern p, uint64_t now_ms);
// "RRGGBB RRGGBB RRGGBB PATTERN", the reply of getLeds.
std::string describe(const LedFrame& f, LedPattern p);

}  // namespace robot
