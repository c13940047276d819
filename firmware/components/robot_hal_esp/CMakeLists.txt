# The ESP-IDF layer: LEDC PWM, PCNT encoders, esp_timer clock, Wi-Fi. Target only.
idf_component_register(SRCS src/hal_esp.cpp INCLUDE_DIRS include
                       REQUIRES robot_core driver esp_timer esp_wifi esp_netif esp_event)
