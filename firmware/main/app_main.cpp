// ESP32 entry point: wires the portable core to LEDC, PCNT, esp_timer and Wi-Fi, and runs
// the Asio server on its own task pinned to the second core. The control step is posted
// to that same io_context every period, so the core is only ever touched from one thread.
// The motor watchdog runs in the esp_timer task: if the control step stops running, it
// brakes the motors itself.
#include <asio.hpp>

#include <memory>

#include "esp_log.h"
#include "esp_task_wdt.h"
#include "esp_timer.h"
#include "freertos/FreeRTOS.h"
#include "freertos/task.h"
#include "nvs_flash.h"
#include "robot_core/robot.hpp"
#include "robot_core/single_channel_encoder.hpp"
#include "robot_core/watchdog.hpp"
#include "robot_core/version.hpp"
#include "robot_crypto/crypto.hpp"
#include "robot_hal_esp/battery_adc.hpp"
#include "robot_hal_esp/mdns_advertise.hpp"
#include "robot_hal_esp/nvs_params.hpp"
#include "robot_hal_esp/sensors.hpp"
#include "robot_hal_esp/status_strip.hpp"
#include "robot_hal_esp/hal_esp.hpp"
#include "robot_net/server.hpp"
#include "sdkconfig.h"

namespace {

constexpr const char* TAG = "pathbot";

robot::RobotConfig make_config() {
    robot::RobotConfig c;
    c.period_ms = CONFIG_ROBOT_PERIOD_MS;
    c.gear_ratio = CONFIG_ROBOT_GEAR_RATIO_MICRO / 1e6;
    c.encoder_pulses = CONFIG_ROBOT_ENCODER_PULSES;
    c.pid = robot::PidGains::from_thesis(CONFIG_ROBOT_PID_P_MILLI / 1000.0, CONFIG_ROBOT_PID_I_MILLI / 1000.0,
                                         CONFIG_ROBOT_PID_D_MILLI / 1000.0, c.period_ms / 1000.0, c.gear_ratio);
#ifdef CONFIG_ROBOT_FEEDFORWARD
    c.feedforward = true;
#else
    c.feedforward = false;
#endif
#ifdef CONFIG_ROBOT_PWM_INVERT
    c.pwm_invert = true;
#else
    c.pwm_invert = false;
#endif
#ifdef CONFIG_ROBOT_LEFT_REVERSED
    c.left_reversed = true;
#endif
#ifdef CONFIG_ROBOT_RIGHT_REVERSED
    c.right_reversed = true;
#endif
    c.wheel_radius_left_m = CONFIG_ROBOT_WHEEL_RADIUS_UM / 1e6;
    c.wheel_radius_right_m = c.wheel_radius_left_m;
    c.track_width_m = CONFIG_ROBOT_TRACK_WIDTH_UM / 1e6;
    c.max_wheel_speed = CONFIG_ROBOT_MAX_WHEEL_SPEED_MRAD / 1000.0;
    c.max_wheel_accel = CONFIG_ROBOT_MAX_WHEEL_ACCEL_MRAD / 1000.0;
    c.deadman_ms = CONFIG_ROBOT_DEADMAN_MS;
    c.watchdog_periods = CONFIG_ROBOT_WATCHDOG_PERIODS;
    c.port = CONFIG_ROBOT_PORT;
    c.max_clients = CONFIG_ROBOT_MAX_CLIENTS;
    c.idle_evict_ms = CONFIG_ROBOT_IDLE_EVICT_MS;
    c.auth_timeout_ms = CONFIG_ROBOT_AUTH_TIMEOUT_MS;
    c.seed_pause_ms = CONFIG_ROBOT_SEED_PAUSE_MS;
    c.seed_first_pause_ms = CONFIG_ROBOT_SEED_FIRST_PAUSE_MS;
    c.battery_cells = CONFIG_ROBOT_BATT_CELLS;
    c.battery_low_v = CONFIG_ROBOT_BATT_LOW_MV / 1000.0;
    c.battery_cutoff_v = CONFIG_ROBOT_BATT_CUTOFF_MV / 1000.0;
    c.battery_samples = CONFIG_ROBOT_BATT_SAMPLES;
    return c;
}

// Channel B wired: quadrature in the PCNT unit; only A: pulses signed by the driven direction.
robot::Encoder& make_encoder(int gpio_a, int gpio_b) {
    if (gpio_b >= 0) return *new robot_esp::PcntQuadrature(gpio_a, gpio_b);
    auto* pulses = new robot_esp::PcntPulses(gpio_a);
    return *new robot::SingleChannelEncoder(*pulses);
}

void io_task(void* arg) {
    auto* io = static_cast<asio::io_context*>(arg);
    auto guard = asio::make_work_guard(*io);
    // The task watchdog (sdkconfig.defaults: 1 s, panic) watches this task; each control step
    // resets it. A freeze of the controller resets the chip, and a reset leaves the motor pins
    // as inputs: no PWM reaches the L298N (firmware/README.md, *Watchdogs*).
    ESP_ERROR_CHECK(esp_task_wdt_add(nullptr));
    io->run();
    vTaskDelete(nullptr);
}

void start_periodic(const char* name, void (*cb)(void*), uint64_t period_us) {
    esp_timer_create_args_t args = {};
    args.callback = cb;
    args.name = name;
    esp_timer_handle_t timer = nullptr;
    ESP_ERROR_CHECK(esp_timer_create(&args, &timer));
    ESP_ERROR_CHECK(esp_timer_start_periodic(timer, period_us));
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
    static robot_esp::LedcMotor left(CONFIG_ROBOT_LEFT_IN1, CONFIG_ROBOT_LEFT_IN2, LEDC_CHANNEL_2,
                                     LEDC_CHANNEL_3, {cfg.pwm_invert, cfg.left_reversed});
    static robot_esp::LedcMotor right(CONFIG_ROBOT_RIGHT_IN1, CONFIG_ROBOT_RIGHT_IN2, LEDC_CHANNEL_0,
                                      LEDC_CHANNEL_1, {cfg.pwm_invert, cfg.right_reversed});
    static robot::Encoder& left_enc = make_encoder(CONFIG_ROBOT_LEFT_ENC_A, CONFIG_ROBOT_LEFT_ENC_B);
    static robot::Encoder& right_enc = make_encoder(CONFIG_ROBOT_RIGHT_ENC_A, CONFIG_ROBOT_RIGHT_ENC_B);
    static robot_esp::EspClock clock;
    static robot::Robot bot(cfg, left, right, left_enc, right_enc, clock);
    static robot_esp::NvsParamStorage params;
    bot.set_log([](std::string_view line) { ESP_LOGI(TAG, "%.*s", static_cast<int>(line.size()), line.data()); });
    bot.set_param_storage(&params);  // what saveParams kept replaces the Kconfig defaults
    for (const auto& r : bot.param_load().reset) ESP_LOGW(TAG, "parameters: reset %s", r.c_str());
    if (!bot.param_load().error.empty()) ESP_LOGW(TAG, "parameters: %s", bot.param_load().error.c_str());
    static robot_esp::StatusStrip leds(CONFIG_ROBOT_LED_GPIO);
    static robot_esp::BatteryAdc battery(CONFIG_ROBOT_BATT_GPIO, CONFIG_ROBOT_BATT_DIVIDER_MILLI / 1000.0);
    bot.set_battery_sensor(&battery);
#ifdef CONFIG_ROBOT_LIDAR
    static robot_esp::UartLidar lidar(static_cast<uart_port_t>(CONFIG_ROBOT_LIDAR_UART), CONFIG_ROBOT_LIDAR_RX_GPIO);
    bot.set_lidar(&lidar);
#endif
#ifdef CONFIG_ROBOT_GYRO
    static robot_esp::Mpu6050Gyro gyro(CONFIG_ROBOT_GYRO_SDA, CONFIG_ROBOT_GYRO_SCL, CONFIG_ROBOT_GYRO_ADDRESS);
    if (gyro.ok()) bot.set_gyro(&gyro);
#endif
    bot.set_network(true, false);  // booting until the first Wi-Fi result
    leds.show(bot.leds());
    static robot::MotorWatchdog watchdog(static_cast<uint64_t>(cfg.watchdog_periods) * cfg.period_ms * 1000);
    static asio::io_context io;

    static const robot_esp::WifiNetwork networks[] = {
        {CONFIG_ROBOT_WIFI_SSID, CONFIG_ROBOT_WIFI_PASSWORD},
        {CONFIG_ROBOT_WIFI_SSID2, CONFIG_ROBOT_WIFI_PASSWORD2},
        {CONFIG_ROBOT_WIFI_SSID3, CONFIG_ROBOT_WIFI_PASSWORD3},
    };
    robot_esp::wifi_connect(networks, 3, CONFIG_ROBOT_WIFI_CONNECT_TIMEOUT_MS, [](bool up) {
        static bool advertised = false;
        if (up && !advertised)
            advertised = robot_esp::mdns_advertise(CONFIG_ROBOT_MDNS_NAME, cfg.port, robot::kFirmwareVersion,
                                                   robot::kProtocolVersion);
        asio::post(io, [up] {
            bot.set_network(false, up);
            if (!up) bot.stop_all();  // no link, no motion
        });
    });

    static robot_crypto::PlatformCrypto crypto;
    robot_net::AuthSettings auth{CONFIG_ROBOT_AUTH_KEY, false, &crypto};
#ifdef CONFIG_ROBOT_AUTH_ALLOW_SEED
    auth.seed_allowed = true;
#endif
    if (auth.key.empty())
        ESP_LOGW(TAG, "no link key (CONFIG_ROBOT_AUTH_KEY): anyone on this network can drive the robot");
    static robot_net::Server server(io, bot, cfg, "0.0.0.0", cfg.port, auth);
    ESP_LOGI(TAG, "command server listening on port %u", server.port());
    // as the thesis did: the GPIO 2 heartbeat starts once the server is up (the status LEDs
    // show the boot and the Wi-Fi before it)
    robot_esp::heartbeat_start(CONFIG_ROBOT_HEARTBEAT_GPIO, CONFIG_ROBOT_HEARTBEAT_MS);

    watchdog.feed(clock.now_us());
    start_periodic("control", [](void*) {
        asio::post(io, [] {
            robot::run_period(bot, watchdog, clock.now_us());
            leds.show(bot.leds());
            esp_task_wdt_reset();  // on the io task: the control loop is alive
        });
    }, cfg.period_ms * 1000ULL);
    // in the esp_timer task, not the io task: it works while the io task is stalled
    start_periodic("motor_watchdog", [](void*) {
        if (watchdog.check(clock.now_us())) {
            left.brake();
            right.brake();
        }
    }, 10 * 1000ULL);

    xTaskCreatePinnedToCore(io_task, "asio", 8192, &io, 5, nullptr, 1);
}
