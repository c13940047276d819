// The thin ESP-IDF layer: LEDC motor outputs, PCNT encoders, esp_timer clock, Wi-Fi station,
// heartbeat LED. Everything it decides (pin duties, encoder direction) comes from robot_core.
#pragma once

#include <cstdint>
#include <functional>

#include "driver/ledc.h"
#include "driver/pulse_cnt.h"
#include "robot_core/bridge.hpp"
#include "robot_core/hal.hpp"

namespace robot_esp {

// One L298N channel pair on two LEDC channels (5 kHz, 13 bit): the duties robot_core's
// bridge_duty() gives, with output_invert as configured (the thesis: inverted).
class LedcMotor : public robot::MotorOutput {
public:
    LedcMotor(int in1_gpio, int in2_gpio, ledc_channel_t ch_in1, ledc_channel_t ch_in2,
              robot::BridgeConfig cfg);
    void set_duty(double duty) override;
    void brake();  // both inputs to duty 0; safe from another task (the watchdog)

private:
    ledc_channel_t in1_, in2_;
    robot::BridgeConfig cfg_;
};

void ledc_timer_init();  // the shared 5 kHz, 13-bit LEDC timer

// Channel A and B: x4 quadrature decoding in the PCNT unit.
class PcntQuadrature : public robot::Encoder {
public:
    PcntQuadrature(int gpio_a, int gpio_b);
    int64_t count() override;

private:
    pcnt_unit_handle_t unit_ = nullptr;
};

// Channel A only: falling edges, as the thesis's GPIO interrupt counted them. Wrap it in
// robot::SingleChannelEncoder for the direction.
class PcntPulses : public robot::PulseCounter {
public:
    explicit PcntPulses(int gpio_a);
    int64_t pulses() override;

private:
    pcnt_unit_handle_t unit_ = nullptr;
};

class EspClock : public robot::Clock {
public:
    uint64_t now_us() override;
};

struct WifiNetwork {
    const char* ssid;
    const char* password;
};

// Station mode: tries each network with a non-empty SSID in turn and restarts the chip when
// none connects (as the thesis did); logs the address. on_link(false) whenever the link
// drops afterwards (it then reconnects to the same network).
void wifi_connect(const WifiNetwork* networks, int count, uint32_t timeout_ms,
                  std::function<void(bool up)> on_link);

// Toggles gpio every interval_ms from an esp_timer (gpio < 0: nothing).
void heartbeat_start(int gpio, uint32_t interval_ms);

}  // namespace robot_esp
