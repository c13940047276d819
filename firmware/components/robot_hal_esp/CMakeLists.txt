# The ESP-IDF layer: LEDC PWM, PCNT encoders, esp_timer clock, Wi-Fi, heartbeat, status LEDs,
# the lidar's UART and the gyro's I2C (sensors),
# the parameters in NVS
# (espressif/led_strip), the battery ADC (esp_adc) and mDNS (espressif/mdns). Target only.
idf_component_register(SRCS src/hal_esp.cpp src/wifi.cpp src/heartbeat.cpp src/status_strip.cpp
                            src/battery_adc.cpp src/mdns_advertise.cpp src/nvs_params.cpp src/sensors.cpp
                       INCLUDE_DIRS include
                       REQUIRES robot_core driver esp_driver_gpio esp_driver_uart esp_driver_i2c esp_timer esp_wifi esp_netif esp_event
                                esp_adc nvs_flash espressif__led_strip espressif__mdns)
