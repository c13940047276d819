# robot_net: the Asio TCP server on top of robot_core (target: espressif/asio; host: libasio-dev).
if(ESP_PLATFORM)
    idf_component_register(SRCS src/server.cpp src/keepalive.cpp INCLUDE_DIRS include
                           REQUIRES robot_core espressif__asio)
else()
    add_library(robot_net STATIC src/server.cpp src/keepalive.cpp)
    target_include_directories(robot_net PUBLIC include)
    target_compile_definitions(robot_net PUBLIC ASIO_STANDALONE ASIO_NO_DEPRECATED)
    target_link_libraries(robot_net PUBLIC robot_core Threads::Threads)
endif()
