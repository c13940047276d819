// The pack's voltage through the board's divider: esp_adc oneshot on ADC1 with its
// calibration scheme (line fitting on the ESP32, curve fitting where the chip has it).
#pragma once

#include "esp_adc/adc_cali.h"
#include "esp_adc/adc_oneshot.h"
#include "robot_core/battery.hpp"

namespace robot_esp {

class BatteryAdc : public robot::BatterySensor {
public:
    // divider: pack volts per volt at the pin; gpio < 0 or not on ADC1: no reading (-1).
    BatteryAdc(int gpio, double divider);
    double volts() override;

private:
    adc_oneshot_unit_handle_t unit_ = nullptr;
    adc_cali_handle_t cali_ = nullptr;
    adc_channel_t channel_ = ADC_CHANNEL_0;
    double divider_;
};

}  // namespace robot_esp
