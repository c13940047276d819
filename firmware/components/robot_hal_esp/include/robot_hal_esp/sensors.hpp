// The robot's optional sensors on the ESP32: the lidar's UART and the gyro's I2C bus. Both
// only move bytes; the LD06 parser and the gyro fusion are robot_core's (lidar.hpp, gyro.hpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "driver/i2c_master.h"
#include "driver/uart.h"
#include "robot_core/hal.hpp"

namespace robot_esp {

// An LD06 / LD19 on a UART at 230400 baud, receive only (its TX into the ESP32's RX; its 3.3 V
// logic needs no level shifter). The driver's 4 KB buffer holds more than a control period.
class UartLidar : public robot::ByteSource {
public:
    UartLidar(uart_port_t port, int rx_gpio);
    std::size_t read(uint8_t* out, std::size_t max) override;  // never waits

private:
    uart_port_t port_;
};

// An MPU-6050 (GY-521 board) on I2C at 400 kHz: the z rate at ±250 °/s full scale, the chip
// face up (its +z is up, so the map frame's +theta is its -z).
class Mpu6050Gyro : public robot::RateGyro {
public:
    Mpu6050Gyro(int sda_gpio, int scl_gpio, uint8_t address);
    bool rate(double& rad_s) override;
    bool ok() const { return dev_ != nullptr; }

private:
    i2c_master_bus_handle_t bus_ = nullptr;
    i2c_master_dev_handle_t dev_ = nullptr;
};

}  // namespace robot_esp
