# robot_core: portable C++17, no ESP-IDF and no Asio. Built by ESP-IDF as a component
# and by firmware/host as a plain static library.
set(ROBOT_CORE_SRCS
    src/auth.cpp src/sealed_channel.cpp src/battery.cpp src/bridge.cpp src/status_leds.cpp src/line_framer.cpp src/seed_framer.cpp src/protocol.cpp src/pid.cpp src/odometry.cpp
    src/follower.cpp src/moves.cpp src/move_commands.cpp src/wheel.cpp src/robot.cpp src/commands.cpp src/command_table.cpp
    src/params.cpp src/param_store.cpp src/param_commands.cpp
    src/fault_detector.cpp src/wheel_test.cpp src/test_commands.cpp src/telemetry.cpp src/seed_dialect.cpp
    src/pose_history.cpp src/lidar.cpp src/gyro.cpp src/admission.cpp)

if(ESP_PLATFORM)
    idf_component_register(SRCS ${ROBOT_CORE_SRCS} INCLUDE_DIRS include)
else()
    add_library(robot_core STATIC ${ROBOT_CORE_SRCS})
    target_include_directories(robot_core PUBLIC include)
    target_compile_features(robot_core PUBLIC cxx_std_17)
endif()
