idf_component_register(SRCS "app_main.cpp"
                       INCLUDE_DIRS "."
                       REQUIRES robot_core robot_net robot_crypto robot_hal_esp nvs_flash esp_wifi
                                esp_netif esp_event esp_timer)
