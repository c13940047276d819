#include "robot_hal_esp/battery_adc.hpp"

#include "esp_adc/adc_cali_scheme.h"
#include "esp_log.h"

namespace robot_esp {

namespace {
constexpr const char* TAG = "pathbot";
constexpr adc_atten_t kAtten = ADC_ATTEN_DB_12;  // about 0.15..2.45 V calibrated at the pin
}  // namespace

BatteryAdc::BatteryAdc(int gpio, double divider) : divider_(divider) {
    adc_unit_t unit;
    if (gpio < 0 || adc_oneshot_io_to_channel(gpio, &unit, &channel_) != ESP_OK || unit != ADC_UNIT_1) {
        ESP_LOGW(TAG, "battery: GPIO %d is not an ADC1 pin (ADC2 is taken by Wi-Fi): no reading", gpio);
        return;
    }
    adc_oneshot_unit_init_cfg_t init = {};
    init.unit_id = ADC_UNIT_1;
    if (adc_oneshot_new_unit(&init, &unit_) != ESP_OK) {
        unit_ = nullptr;
        return;
    }
    adc_oneshot_chan_cfg_t chan = {};
    chan.atten = kAtten;
    chan.bitwidth = ADC_BITWIDTH_DEFAULT;
    ESP_ERROR_CHECK(adc_oneshot_config_channel(unit_, channel_, &chan));
#if ADC_CALI_SCHEME_CURVE_FITTING_SUPPORTED
    adc_cali_curve_fitting_config_t cal = {};
    cal.unit_id = ADC_UNIT_1;
    cal.chan = channel_;
    cal.atten = kAtten;
    cal.bitwidth = ADC_BITWIDTH_DEFAULT;
    if (adc_cali_create_scheme_curve_fitting(&cal, &cali_) != ESP_OK) cali_ = nullptr;
#elif ADC_CALI_SCHEME_LINE_FITTING_SUPPORTED
    adc_cali_line_fitting_config_t cal = {};
    cal.unit_id = ADC_UNIT_1;
    cal.atten = kAtten;
    cal.bitwidth = ADC_BITWIDTH_DEFAULT;
    if (adc_cali_create_scheme_line_fitting(&cal, &cali_) != ESP_OK) cali_ = nullptr;
#endif
    if (cali_ == nullptr) ESP_LOGW(TAG, "battery: no ADC calibration in eFuse; readings are raw estimates");
}

// One reading in pack volts; the core averages them over several control periods.
double BatteryAdc::volts() {
    if (unit_ == nullptr) return -1.0;
    int raw = 0;
    if (adc_oneshot_read(unit_, channel_, &raw) != ESP_OK) return -1.0;
    int mv = 0;
    if (cali_ == nullptr || adc_cali_raw_to_voltage(cali_, raw, &mv) != ESP_OK)
        mv = raw * 2450 / 4095;  // uncalibrated: the nominal 12 dB range
    return mv / 1000.0 * divider_;
}

}  // namespace robot_esp
