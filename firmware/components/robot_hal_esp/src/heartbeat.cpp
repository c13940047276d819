// The thesis's heartbeat: the dev board's LED (GPIO2) toggles every 800 ms while it runs.
#include "driver/gpio.h"
#include "esp_timer.h"
#include "robot_hal_esp/hal_esp.hpp"

namespace robot_esp {

void heartbeat_start(int gpio, uint32_t interval_ms) {
    if (gpio < 0) return;
    static int pin = gpio;
    static int level = 0;
    gpio_config_t io = {};
    io.pin_bit_mask = 1ULL << pin;
    io.mode = GPIO_MODE_OUTPUT;
    ESP_ERROR_CHECK(gpio_config(&io));
    esp_timer_create_args_t args = {};
    args.callback = [](void*) {
        level = !level;
        gpio_set_level(static_cast<gpio_num_t>(pin), level);
    };
    args.name = "heartbeat";
    esp_timer_handle_t timer = nullptr;
    ESP_ERROR_CHECK(esp_timer_create(&args, &timer));
    ESP_ERROR_CHECK(esp_timer_start_periodic(timer, interval_ms * 1000ULL));
}

}  // namespace robot_esp
