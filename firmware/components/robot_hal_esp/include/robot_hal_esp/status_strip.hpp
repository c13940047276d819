// The three WS2812B status LEDs on one data pin, through espressif/led_strip (RMT).
#pragma once

#include "led_strip.h"
#include "robot_core/status_leds.hpp"

namespace robot_esp {

class StatusStrip {
public:
    explicit StatusStrip(int gpio);        // gpio < 0: no strip, show() does nothing
    void show(const robot::LedFrame& f);   // writes only when the colours changed

private:
    led_strip_handle_t strip_ = nullptr;
    robot::LedFrame last_{};
    bool shown_ = false;
};

}  // namespace robot_esp
