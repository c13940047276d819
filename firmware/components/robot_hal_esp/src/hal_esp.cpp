#include "robot_hal_esp/hal_esp.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "esp_event.h"
#include "esp_log.h"
#include "esp_netif.h"
#include "esp_timer.h"
#include "esp_wifi.h"

namespace robot_esp {

namespace {
constexpr const char* TAG = "robot_hal";
constexpr ledc_mode_t kMode = LEDC_LOW_SPEED_MODE;
constexpr ledc_timer_t kTimer = LEDC_TIMER_0;
constexpr uint32_t kMaxDuty = (1u << 13) - 1;  // 13-bit resolution
constexpr int kLimit = 30000;                  // PCNT counts before the watch point folds them

void channel_init(int gpio, ledc_channel_t ch) {
    ledc_channel_config_t c;
    std::memset(&c, 0, sizeof c);
    c.gpio_num = gpio;
    c.speed_mode = kMode;
    c.channel = ch;
    c.intr_type = LEDC_INTR_DISABLE;
    c.timer_sel = kTimer;
    c.duty = 0;
    c.hpoint = 0;
    ESP_ERROR_CHECK(ledc_channel_config(&c));
}

void write_duty(ledc_channel_t ch, uint32_t duty) {
    ESP_ERROR_CHECK(ledc_set_duty(kMode, ch, duty));
    ESP_ERROR_CHECK(ledc_update_duty(kMode, ch));
}
}  // namespace

void ledc_timer_init() {
    ledc_timer_config_t t;
    std::memset(&t, 0, sizeof t);
    t.speed_mode = kMode;
    t.duty_resolution = LEDC_TIMER_13_BIT;
    t.timer_num = kTimer;
    t.freq_hz = 5000;
    t.clk_cfg = LEDC_AUTO_CLK;
    ESP_ERROR_CHECK(ledc_timer_config(&t));
}

LedcMotor::LedcMotor(int in1, int in2, ledc_channel_t fwd, ledc_channel_t back)
    : fwd_(fwd), back_(back) {
    channel_init(in1, fwd_);
    channel_init(in2, back_);
}

void LedcMotor::set_duty(double duty) {
    duty = std::clamp(duty, -1.0, 1.0);
    const auto counts = static_cast<uint32_t>(std::lround(std::fabs(duty) * kMaxDuty));
    sign_ = counts == 0 ? 0 : (duty > 0 ? 1 : -1);
    // the idle channel first, so the bridge never sees both inputs driven
    if (duty >= 0) {
        write_duty(back_, 0);
        write_duty(fwd_, counts);
    } else {
        write_duty(fwd_, 0);
        write_duty(back_, counts);
    }
}

PcntEncoder::PcntEncoder(int gpio_a, int gpio_b, const LedcMotor& motor)
    : motor_(motor), single_(gpio_b < 0) {
    pcnt_unit_config_t uc;
    std::memset(&uc, 0, sizeof uc);
    uc.low_limit = -kLimit;
    uc.high_limit = kLimit;
    uc.flags.accum_count = 1;  // the driver folds each overflow at the limits into the count
    ESP_ERROR_CHECK(pcnt_new_unit(&uc, &unit_));
    pcnt_glitch_filter_config_t filter = {.max_glitch_ns = 1000};
    ESP_ERROR_CHECK(pcnt_unit_set_glitch_filter(unit_, &filter));
    pcnt_chan_config_t ca;
    std::memset(&ca, 0, sizeof ca);
    ca.edge_gpio_num = gpio_a;
    ca.level_gpio_num = single_ ? -1 : gpio_b;
    pcnt_channel_handle_t chan_a = nullptr;
    ESP_ERROR_CHECK(pcnt_new_channel(unit_, &ca, &chan_a));
    if (single_) {
        // count both edges of A; the direction comes from the motor's sign at read time
        ESP_ERROR_CHECK(pcnt_channel_set_edge_action(chan_a, PCNT_CHANNEL_EDGE_ACTION_INCREASE,
                                                     PCNT_CHANNEL_EDGE_ACTION_INCREASE));
    } else {
        pcnt_chan_config_t cb;
        std::memset(&cb, 0, sizeof cb);
        cb.edge_gpio_num = gpio_b;
        cb.level_gpio_num = gpio_a;
        pcnt_channel_handle_t chan_b = nullptr;
        ESP_ERROR_CHECK(pcnt_new_channel(unit_, &cb, &chan_b));
        // x4 quadrature decoding
        ESP_ERROR_CHECK(pcnt_channel_set_edge_action(chan_a, PCNT_CHANNEL_EDGE_ACTION_DECREASE,
                                                     PCNT_CHANNEL_EDGE_ACTION_INCREASE));
        ESP_ERROR_CHECK(pcnt_channel_set_level_action(chan_a, PCNT_CHANNEL_LEVEL_ACTION_KEEP,
                                                      PCNT_CHANNEL_LEVEL_ACTION_INVERSE));
        ESP_ERROR_CHECK(pcnt_channel_set_edge_action(chan_b, PCNT_CHANNEL_EDGE_ACTION_INCREASE,
                                                     PCNT_CHANNEL_EDGE_ACTION_DECREASE));
        ESP_ERROR_CHECK(pcnt_channel_set_level_action(chan_b, PCNT_CHANNEL_LEVEL_ACTION_KEEP,
                                                      PCNT_CHANNEL_LEVEL_ACTION_INVERSE));
    }
    // overflow compensation needs watch points at both limits
    ESP_ERROR_CHECK(pcnt_unit_add_watch_point(unit_, kLimit));
    ESP_ERROR_CHECK(pcnt_unit_add_watch_point(unit_, -kLimit));
    ESP_ERROR_CHECK(pcnt_unit_enable(unit_));
    ESP_ERROR_CHECK(pcnt_unit_clear_count(unit_));
    ESP_ERROR_CHECK(pcnt_unit_start(unit_));
}

int64_t PcntEncoder::count() {
    int raw = 0;
    ESP_ERROR_CHECK(pcnt_unit_get_count(unit_, &raw));  // accumulated across overflows
    const int64_t total = raw;
    if (!single_) return total;
    const int64_t delta = total - last_raw_;
    last_raw_ = raw;
    single_total_ += motor_.sign() >= 0 ? delta : -delta;
    return single_total_;
}

uint64_t EspClock::now_us() { return static_cast<uint64_t>(esp_timer_get_time()); }

namespace {
std::function<void(bool)> g_on_link;

void on_wifi_event(void*, esp_event_base_t base, int32_t id, void*) {
    if (base == WIFI_EVENT && id == WIFI_EVENT_STA_START) {
        esp_wifi_connect();
    } else if (base == WIFI_EVENT && id == WIFI_EVENT_STA_DISCONNECTED) {
        ESP_LOGW(TAG, "Wi-Fi link down: motors stop, reconnecting");
        if (g_on_link) g_on_link(false);
        esp_wifi_connect();
    } else if (base == IP_EVENT && id == IP_EVENT_STA_GOT_IP) {
        ESP_LOGI(TAG, "Wi-Fi link up");
        if (g_on_link) g_on_link(true);
    }
}
}  // namespace

void wifi_start(const char* ssid, const char* password, std::function<void(bool)> on_link) {
    g_on_link = std::move(on_link);
    ESP_ERROR_CHECK(esp_netif_init());
    ESP_ERROR_CHECK(esp_event_loop_create_default());
    esp_netif_create_default_wifi_sta();
    wifi_init_config_t init = WIFI_INIT_CONFIG_DEFAULT();
    ESP_ERROR_CHECK(esp_wifi_init(&init));
    ESP_ERROR_CHECK(esp_event_handler_register(WIFI_EVENT, ESP_EVENT_ANY_ID, &on_wifi_event, nullptr));
    ESP_ERROR_CHECK(esp_event_handler_register(IP_EVENT, IP_EVENT_STA_GOT_IP, &on_wifi_event, nullptr));
    wifi_config_t cfg;
    std::memset(&cfg, 0, sizeof cfg);
    std::strncpy(reinterpret_cast<char*>(cfg.sta.ssid), ssid, sizeof cfg.sta.ssid - 1);
    std::strncpy(reinterpret_cast<char*>(cfg.sta.password), password, sizeof cfg.sta.password - 1);
    ESP_ERROR_CHECK(esp_wifi_set_mode(WIFI_MODE_STA));
    ESP_ERROR_CHECK(esp_wifi_set_config(WIFI_IF_STA, &cfg));
    ESP_ERROR_CHECK(esp_wifi_set_ps(WIFI_PS_NONE));  // low latency for the command link
    ESP_ERROR_CHECK(esp_wifi_start());
}

}  // namespace robot_esp
