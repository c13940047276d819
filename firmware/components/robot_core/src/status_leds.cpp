#include "robot_core/status_leds.hpp"

#include <cstdio>

#include "robot_core/robot.hpp"

namespace robot {

namespace {

constexpr Rgb kOff{0, 0, 0}, kWhite{60, 60, 60}, kMagenta{80, 0, 80}, kBlue{0, 0, 90},
    kCyan{0, 70, 70}, kGreen{0, 90, 0}, kAmber{90, 45, 0}, kOrange{100, 25, 0}, kRed{110, 0, 0};

LedFrame all(Rgb c) { return {c, c, c}; }

// On for on_ms at the start of every period_ms.
bool blink(uint64_t t, uint64_t period_ms, uint64_t on_ms) { return t % period_ms < on_ms; }

LedFrame chase(Rgb c, uint64_t t, uint64_t step_ms) {
    LedFrame f = all(kOff);
    f[(t / step_ms) % 3] = c;
    return f;
}

}  // namespace

const char* to_string(LedPattern p) {
    switch (p) {
        case LedPattern::Booting: return "booting";
        case LedPattern::NoWifi: return "no-wifi";
        case LedPattern::Waiting: return "waiting";
        case LedPattern::Connected: return "connected";
        case LedPattern::Manual: return "manual";
        case LedPattern::Auto: return "auto";
        case LedPattern::Arrived: return "arrived";
        case LedPattern::Stopped: return "stopped";
        case LedPattern::LowBattery: return "low-battery";
        case LedPattern::Cutoff: return "cutoff";
        case LedPattern::Fault: return "fault";
    }
    return "booting";
}

// The most urgent condition wins: fault, the pack, start-up and the network, then motion.
LedPattern choose_pattern(const LedInputs& in) {
    if (in.state == State::Fault) return LedPattern::Fault;
    if (in.battery == BatteryLevel::Cutoff) return LedPattern::Cutoff;
    if (in.booting) return LedPattern::Booting;
    if (!in.wifi) return LedPattern::NoWifi;
    if (in.battery == BatteryLevel::Low && in.state != State::Driving) return LedPattern::LowBattery;
    if (in.state == State::Driving) return in.mode == Mode::Auto ? LedPattern::Auto : LedPattern::Manual;
    if (in.state == State::Testing) return LedPattern::Manual;
    if (in.state == State::Arrived) return LedPattern::Arrived;
    if (in.state == State::Stopped || in.state == State::Blocked) return LedPattern::Stopped;
    return in.clients > 0 ? LedPattern::Connected : LedPattern::Waiting;
}

LedFrame render(LedPattern p, uint64_t t) {
    switch (p) {
        case LedPattern::Booting: return all(kWhite);
        case LedPattern::NoWifi: return all(blink(t, 2000, 1000) ? kMagenta : kOff);
        case LedPattern::Waiting: return chase(kBlue, t, 400);
        case LedPattern::Connected: return all(kBlue);
        case LedPattern::Manual: return all(kCyan);
        case LedPattern::Auto: return chase(kGreen, t, 200);
        case LedPattern::Arrived: return all(kGreen);
        case LedPattern::Stopped:
            return all(blink(t, 1000, 100) || (t % 1000 >= 200 && t % 1000 < 300) ? kAmber : kOff);
        case LedPattern::LowBattery: return all(blink(t, 500, 250) ? kOrange : kOff);
        case LedPattern::Cutoff: return all(kRed);
        case LedPattern::Fault: return all(blink(t, 200, 100) ? kRed : kOff);
    }
    return all(kOff);
}

std::string describe(const LedFrame& f, LedPattern p) {
    std::string s;
    char buf[8];
    for (const Rgb& c : f) {
        std::snprintf(buf, sizeof buf, "%02x%02x%02x", c.r, c.g, c.b);
        s += buf;
        s += ' ';
    }
    return s + to_string(p);
}

}  // namespace robot
