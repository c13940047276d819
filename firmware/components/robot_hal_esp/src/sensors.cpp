#include "robot_hal_esp/sensors.hpp"

#include <cmath>

#include "esp_log.h"

namespace robot_esp {

namespace {
constexpr const char* TAG = "sensors";
constexpr int kLidarBaud = 230400;
constexpr int kUartBuffer = 4096;
constexpr int kI2cTimeoutMs = 5;
constexpr uint8_t kPwrMgmt1 = 0x6B, kConfig = 0x1A, kGyroConfig = 0x1B, kGyroZoutH = 0x47;
constexpr double kLsbPerDegS = 131.0;  // at ±250 °/s
}  // namespace

UartLidar::UartLidar(uart_port_t port, int rx_gpio) : port_(port) {
    uart_config_t c = {};
    c.baud_rate = kLidarBaud;
    c.data_bits = UART_DATA_8_BITS;
    c.parity = UART_PARITY_DISABLE;
    c.stop_bits = UART_STOP_BITS_1;
    c.flow_ctrl = UART_HW_FLOWCTRL_DISABLE;
    c.source_clk = UART_SCLK_DEFAULT;
    ESP_ERROR_CHECK(uart_driver_install(port_, kUartBuffer, 0, 0, nullptr, 0));
    ESP_ERROR_CHECK(uart_param_config(port_, &c));
    ESP_ERROR_CHECK(uart_set_pin(port_, UART_PIN_NO_CHANGE, rx_gpio, UART_PIN_NO_CHANGE, UART_PIN_NO_CHANGE));
}

std::size_t UartLidar::read(uint8_t* out, std::size_t max) {
    const int n = uart_read_bytes(port_, out, static_cast<uint32_t>(max), 0);
    return n > 0 ? static_cast<std::size_t>(n) : 0;
}

Mpu6050Gyro::Mpu6050Gyro(int sda_gpio, int scl_gpio, uint8_t address) {
    i2c_master_bus_config_t bus = {};
    bus.i2c_port = I2C_NUM_0;
    bus.sda_io_num = static_cast<gpio_num_t>(sda_gpio);
    bus.scl_io_num = static_cast<gpio_num_t>(scl_gpio);
    bus.clk_source = I2C_CLK_SRC_DEFAULT;
    bus.glitch_ignore_cnt = 7;
    bus.flags.enable_internal_pullup = true;  // the GY-521 has its own 4.7 kOhm to 3.3 V too
    if (i2c_new_master_bus(&bus, &bus_) != ESP_OK) {
        ESP_LOGE(TAG, "gyro: no I2C bus on SDA %d SCL %d", sda_gpio, scl_gpio);
        return;
    }
    i2c_device_config_t dev = {};
    dev.dev_addr_length = I2C_ADDR_BIT_LEN_7;
    dev.device_address = address;
    dev.scl_speed_hz = 400000;
    if (i2c_master_bus_add_device(bus_, &dev, &dev_) != ESP_OK) {
        dev_ = nullptr;
        return;
    }
    // wake, clock from the gyro's PLL; low-pass at 44 Hz; ±250 °/s
    const uint8_t init[][2] = {{kPwrMgmt1, 0x01}, {kConfig, 0x03}, {kGyroConfig, 0x00}};
    for (const auto& w : init)
        if (i2c_master_transmit(dev_, w, 2, kI2cTimeoutMs) != ESP_OK) {
            ESP_LOGE(TAG, "gyro: no MPU-6050 at 0x%02x", address);
            dev_ = nullptr;
            return;
        }
    ESP_LOGI(TAG, "gyro: MPU-6050 at 0x%02x", address);
}

bool Mpu6050Gyro::rate(double& rad_s) {
    if (dev_ == nullptr) return false;
    const uint8_t reg = kGyroZoutH;
    uint8_t b[2];
    if (i2c_master_transmit_receive(dev_, &reg, 1, b, 2, kI2cTimeoutMs) != ESP_OK) return false;
    const int16_t raw = static_cast<int16_t>((b[0] << 8) | b[1]);
    rad_s = -raw / kLsbPerDegS * (M_PI / 180.0);  // face up: +theta (clockwise from above) is -z
    return true;
}

}  // namespace robot_esp
