// The thin ESP-IDF layer: LEDC motor outputs, PCNT encoders, esp_timer clock, Wi-Fi station.
#pragma once

#include <cstdint>
#include <functional>

#include "driver/ledc.h"
#include "driver/pulse_cnt.h"
#include "robot_core/hal.hpp"

namespace robot_esp {

// One L298N channel pair: PWM on IN1 drives forward, on IN2 backward (5 kHz, 13 bit).
class LedcMotor : public robot::MotorOutput {
public:
    LedcMotor(int in1_gpio, int in2_gpio, ledc_channel_t ch_fwd, ledc_channel_t ch_back);
    void set_duty(double duty) override;
    int sign() const { return sign_; }

private:
    ledc_channel_t fwd_, back_;
    int sign_ = 0;
};

void ledc_timer_init();  // the shared 5 kHz, 13-bit LEDC timer

// Quadrature (A and B) or single-channel (A only; direction from the motor) counting.
class PcntEncoder : public robot::Encoder {
public:
    PcntEncoder(int gpio_a, int gpio_b, const LedcMotor& motor);
    int64_t count() override;

private:
    pcnt_unit_handle_t unit_ = nullptr;
    const LedcMotor& motor_;
    bool single_;
    int last_raw_ = 0;
    int64_t single_total_ = 0;
};

class EspClock : public robot::Clock {
public:
    uint64_t now_us() override;
};

// Station mode with reconnect; on_link(false) is called whenever the link drops.
void wifi_start(const char* ssid, const char* password, std::function<void(bool up)> on_link);

}  // namespace robot_esp
