// ESP32 entry point: wires the portable core to LEDC, PCNT, esp_timer and Wi-Fi, and runs
// the Asio server on its own task pinned to the second core. The control step is posted
// to that same io_context every period, so the core is only ever touched from one thread.
#include <asio.hpp>

#include "esp_log.h"
#include "esp_timer.h"
#include "freertos/FreeRTOS.h"
#include "freertos/task.h"
#include "nvs_flash.h"
#include "robot_core/robot.hpp"
#include "robot_hal_esp/hal_esp.hpp"
#include "robot_net/server.hpp"
#include "sdkconfig.h"

namespace {

constexpr const char* TAG = "pathbot";

robot::RobotConfig make_config() {
    robot::RobotConfig c;
    c.period_ms = CONFIG_ROBOT_PERIOD_MS;
    c.pid = robot::PidGains::from_seed(CONFIG_ROBOT_PID_P_MILLI / 1000.0,
                                       CONFIG_ROBOT_PID_I_MILLI / 1000.0,
                                       CONFIG_ROBOT_PID_D_MILLI / 1000.0, c.period_ms / 1000.0);
    c.ticks_per_rev = CONFIG_ROBOT_TICKS_PER_REV;
    c.wheel_radius_m = CONFIG_ROBOT_WHEEL_RADIUS_UM / 1e6;
    c.track_width_m = CONFIG_ROBOT_TRACK_WIDTH_UM / 1e6;
    c.max_wheel_speed = CONFIG_ROBOT_MAX_WHEEL_SPEED_MRAD / 1000.0;
    c.deadman_ms = CONFIG_ROBOT_DEADMAN_MS;
    c.port = CONFIG_ROBOT_PORT;
    c.max_clients = CONFIG_ROBOT_MAX_CLIENTS;
    return c;
}

void io_task(void* arg) {
    auto* io = static_cast<asio::io_context*>(arg);
    auto guard = asio::make_work_guard(*io);
    io->run();
    vTaskDelete(nullptr);
}

}  // namespace

extern "C" void app_main() {
    esp_err_t err = nvs_flash_init();
    if (err == ESP_ERR_NVS_NO_FREE_PAGES || err == ESP_ERR_NVS_NEW_VERSION_FOUND) {
        ESP_ERROR_CHECK(nvs_flash_erase());
        err = nvs_flash_init();
    }
    ESP_ERROR_CHECK(err);

    static robot::RobotConfig cfg = make_config();
    robot_esp::ledc_timer_init();
    static robot_esp::LedcMotor left(CONFIG_ROBOT_LEFT_IN1, CONFIG_ROBOT_LEFT_IN2, LEDC_CHANNEL_0, LEDC_CHANNEL_1);
    static robot_esp::LedcMotor right(CONFIG_ROBOT_RIGHT_IN1, CONFIG_ROBOT_RIGHT_IN2, LEDC_CHANNEL_2, LEDC_CHANNEL_3);
    static robot_esp::PcntEncoder left_enc(CONFIG_ROBOT_LEFT_ENC_A, CONFIG_ROBOT_LEFT_ENC_B, left);
    static robot_esp::PcntEncoder right_enc(CONFIG_ROBOT_RIGHT_ENC_A, CONFIG_ROBOT_RIGHT_ENC_B, right);
    static robot_esp::EspClock clock;
    static robot::Robot bot(cfg, left, right, left_enc, right_enc, clock);
    static asio::io_context io;

    robot_esp::wifi_start(CONFIG_ROBOT_WIFI_SSID, CONFIG_ROBOT_WIFI_PASSWORD, [](bool up) {
        if (!up) asio::post(io, [] { bot.stop_all(); });  // no link, no motion
    });

    static robot_net::Server server(io, bot, cfg, "0.0.0.0", cfg.port);
    ESP_LOGI(TAG, "command server on port %u", server.port());

    esp_timer_create_args_t targs = {};
    targs.callback = [](void*) { asio::post(io, [] { bot.control_step(); }); };
    targs.name = "control";
    esp_timer_handle_t timer = nullptr;
    ESP_ERROR_CHECK(esp_timer_create(&targs, &timer));
    ESP_ERROR_CHECK(esp_timer_start_periodic(timer, cfg.period_ms * 1000ULL));

    xTaskCreatePinnedToCore(io_task, "asio", 8192, &io, 5, nullptr, 1);
}
