# robot_crypto: AuthCrypto on Mbed TLS (target: ESP-IDF's mbedtls; host: libmbedtls-dev).
if(ESP_PLATFORM)
    idf_component_register(SRCS src/crypto.cpp INCLUDE_DIRS include
                           REQUIRES robot_core mbedtls esp_hw_support)
else()
    find_library(MBEDCRYPTO mbedcrypto REQUIRED)
    add_library(robot_crypto STATIC src/crypto.cpp)
    target_include_directories(robot_crypto PUBLIC include)
    target_link_libraries(robot_crypto PUBLIC robot_core ${MBEDCRYPTO})
endif()
