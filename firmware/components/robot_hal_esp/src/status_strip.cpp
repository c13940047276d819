#include "robot_hal_esp/status_strip.hpp"

#include "esp_log.h"

namespace robot_esp {

StatusStrip::StatusStrip(int gpio) {
    if (gpio < 0) return;
    led_strip_config_t cfg = {};
    cfg.strip_gpio_num = gpio;
    cfg.max_leds = 3;
    cfg.led_model = LED_MODEL_WS2812;
    cfg.color_component_format = LED_STRIP_COLOR_COMPONENT_FMT_GRB;
    led_strip_rmt_config_t rmt = {};
    rmt.clk_src = RMT_CLK_SRC_DEFAULT;
    rmt.resolution_hz = 10 * 1000 * 1000;
    if (led_strip_new_rmt_device(&cfg, &rmt, &strip_) != ESP_OK) {
        ESP_LOGE("pathbot", "status LEDs on GPIO %d: RMT set-up failed", gpio);
        strip_ = nullptr;
    }
}

void StatusStrip::show(const robot::LedFrame& f) {
    if (strip_ == nullptr || (shown_ && f == last_)) return;
    for (uint32_t i = 0; i < f.size(); ++i) led_strip_set_pixel(strip_, i, f[i].r, f[i].g, f[i].b);
    led_strip_refresh(strip_);
    last_ = f;
    shown_ = true;
}

}  // namespace robot_esp
