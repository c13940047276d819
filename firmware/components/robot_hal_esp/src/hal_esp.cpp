#include "robot_hal_esp/hal_esp.hpp"

#include <cstring>

#include "esp_timer.h"

namespace robot_esp {

namespace {
constexpr ledc_mode_t kMode = LEDC_LOW_SPEED_MODE;
constexpr ledc_timer_t kTimer = LEDC_TIMER_0;
constexpr int kLimit = 30000;  // PCNT counts before the watch point folds them

void channel_init(int gpio, ledc_channel_t ch, bool invert) {
    ledc_channel_config_t c;
    std::memset(&c, 0, sizeof c);
    c.gpio_num = gpio;
    c.speed_mode = kMode;
    c.channel = ch;
    c.intr_type = LEDC_INTR_DISABLE;
    c.timer_sel = kTimer;
    c.duty = 0;
    c.hpoint = 0;
    c.flags.output_invert = invert ? 1 : 0;
    ESP_ERROR_CHECK(ledc_channel_config(&c));
}

void write_duty(ledc_channel_t ch, uint32_t duty) {
    ESP_ERROR_CHECK(ledc_set_duty(kMode, ch, duty));
    ESP_ERROR_CHECK(ledc_update_duty(kMode, ch));
}

pcnt_unit_handle_t new_unit() {
    pcnt_unit_config_t uc;
    std::memset(&uc, 0, sizeof uc);
    uc.low_limit = -kLimit;
    uc.high_limit = kLimit;
    uc.flags.accum_count = 1;  // the driver folds each overflow at the limits into the count
    pcnt_unit_handle_t unit = nullptr;
    ESP_ERROR_CHECK(pcnt_new_unit(&uc, &unit));
    pcnt_glitch_filter_config_t filter = {.max_glitch_ns = 1000};
    ESP_ERROR_CHECK(pcnt_unit_set_glitch_filter(unit, &filter));
    return unit;
}

void start_unit(pcnt_unit_handle_t unit) {
    // overflow compensation needs watch points at both limits
    ESP_ERROR_CHECK(pcnt_unit_add_watch_point(unit, kLimit));
    ESP_ERROR_CHECK(pcnt_unit_add_watch_point(unit, -kLimit));
    ESP_ERROR_CHECK(pcnt_unit_enable(unit));
    ESP_ERROR_CHECK(pcnt_unit_clear_count(unit));
    ESP_ERROR_CHECK(pcnt_unit_start(unit));
}

pcnt_channel_handle_t new_channel(pcnt_unit_handle_t unit, int edge_gpio, int level_gpio) {
    pcnt_chan_config_t cc;
    std::memset(&cc, 0, sizeof cc);
    cc.edge_gpio_num = edge_gpio;
    cc.level_gpio_num = level_gpio;
    pcnt_channel_handle_t ch = nullptr;
    ESP_ERROR_CHECK(pcnt_new_channel(unit, &cc, &ch));
    return ch;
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

LedcMotor::LedcMotor(int in1, int in2, ledc_channel_t ch1, ledc_channel_t ch2, robot::BridgeConfig cfg)
    : in1_(ch1), in2_(ch2), cfg_(cfg) {
    channel_init(in1, in1_, cfg_.invert);
    channel_init(in2, in2_, cfg_.invert);
}

void LedcMotor::set_duty(double duty) {
    const robot::BridgeDuty d = robot::bridge_duty(duty, cfg_);
    // the idle input first, so the bridge never sees both inputs driven
    if (d.in1 == 0) {
        write_duty(in1_, 0);
        write_duty(in2_, d.in2);
    } else {
        write_duty(in2_, 0);
        write_duty(in1_, d.in1);
    }
}

void LedcMotor::brake() {
    ledc_set_duty(kMode, in1_, 0);
    ledc_update_duty(kMode, in1_);
    ledc_set_duty(kMode, in2_, 0);
    ledc_update_duty(kMode, in2_);
}

PcntQuadrature::PcntQuadrature(int gpio_a, int gpio_b) : unit_(new_unit()) {
    pcnt_channel_handle_t a = new_channel(unit_, gpio_a, gpio_b);
    pcnt_channel_handle_t b = new_channel(unit_, gpio_b, gpio_a);
    ESP_ERROR_CHECK(pcnt_channel_set_edge_action(a, PCNT_CHANNEL_EDGE_ACTION_DECREASE,
                                                 PCNT_CHANNEL_EDGE_ACTION_INCREASE));
    ESP_ERROR_CHECK(pcnt_channel_set_level_action(a, PCNT_CHANNEL_LEVEL_ACTION_KEEP,
                                                  PCNT_CHANNEL_LEVEL_ACTION_INVERSE));
    ESP_ERROR_CHECK(pcnt_channel_set_edge_action(b, PCNT_CHANNEL_EDGE_ACTION_INCREASE,
                                                 PCNT_CHANNEL_EDGE_ACTION_DECREASE));
    ESP_ERROR_CHECK(pcnt_channel_set_level_action(b, PCNT_CHANNEL_LEVEL_ACTION_KEEP,
                                                  PCNT_CHANNEL_LEVEL_ACTION_INVERSE));
    start_unit(unit_);
}

int64_t PcntQuadrature::count() {
    int raw = 0;
    ESP_ERROR_CHECK(pcnt_unit_get_count(unit_, &raw));  // accumulated across overflows
    return raw;
}

PcntPulses::PcntPulses(int gpio_a) : unit_(new_unit()) {
    pcnt_channel_handle_t a = new_channel(unit_, gpio_a, -1);
    // falling edges only, one count a pulse (the thesis: GPIO_INTR_NEGEDGE)
    ESP_ERROR_CHECK(pcnt_channel_set_edge_action(a, PCNT_CHANNEL_EDGE_ACTION_HOLD,
                                                 PCNT_CHANNEL_EDGE_ACTION_INCREASE));
    start_unit(unit_);
}

int64_t PcntPulses::pulses() {
    int raw = 0;
    ESP_ERROR_CHECK(pcnt_unit_get_count(unit_, &raw));
    return raw;
}

uint64_t EspClock::now_us() { return static_cast<uint64_t>(esp_timer_get_time()); }

}  // namespace robot_esp
