# The ESP-IDF layer: LEDC PWM, PCNT encoders, esp_timer clock, Wi-Fi, heartbeat. Target only.
idf_component_register(SRCS src/hal_esp.cpp src/wifi.cpp src/heartbeat.cpp INCLUDE_DIRS include
                       REQUIRES robot_core driver esp_driver_gpio esp_timer esp_wifi esp_netif esp_event)
