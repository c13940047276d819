# Host build: robot_core + robot_net + simulated hardware = robot-sim, plus the unit tests.
cmake_minimum_required(VERSION 3.16)
project(pathbot_robot_host CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
option(ROBOT_FUZZ "build the libFuzzer target (needs clang)" OFF)
option(ROBOT_SANITIZE_TESTS "also build and run the unit tests under ASan and UBSan" ON)

find_package(Threads REQUIRED)
set(WARNINGS -Wall -Wextra -Werror)
set(FW ${CMAKE_CURRENT_SOURCE_DIR}/..)

add_subdirectory(${FW}/components/robot_core robot_core)
add_subdirectory(${FW}/components/robot_net robot_net)
add_subdirectory(${FW}/components/robot_crypto robot_crypto)
target_compile_options(robot_core PRIVATE ${WARNINGS})
target_compile_options(robot_net PRIVATE ${WARNINGS})
target_compile_options(robot_crypto PRIVATE ${WARNINGS})

add_library(sim_hal STATIC sim_hal.cpp sim_lidar.cpp world_map.cpp map_upload.cpp input_file.cpp)
target_include_directories(sim_hal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sim_hal PUBLIC robot_core)
target_compile_options(sim_hal PRIVATE ${WARNINGS})

add_executable(robot-sim main.cpp key_file.cpp lockstep.cpp param_file.cpp sim_faults.cpp sim_commands.cpp)
target_link_libraries(robot-sim PRIVATE robot_net robot_crypto sim_hal)
target_compile_options(robot-sim PRIVATE ${WARNINGS})

add_executable(wheel-step wheel_step.cpp)
target_link_libraries(wheel-step PRIVATE sim_hal)
target_compile_options(wheel-step PRIVATE ${WARNINGS})

file(GLOB CORE_SRCS ${FW}/components/robot_core/src/*.cpp)
file(GLOB TEST_SRCS ${FW}/test/*.cpp)

if(ROBOT_FUZZ)
    add_executable(fuzz_protocol ${FW}/test/fuzz/fuzz_protocol.cpp ${CORE_SRCS} sim_hal.cpp sim_lidar.cpp world_map.cpp
                   map_upload.cpp input_file.cpp sim_commands.cpp sim_faults.cpp lockstep.cpp)
    target_include_directories(fuzz_protocol PRIVATE ${FW}/components/robot_core/include
                               ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(fuzz_protocol PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_protocol PRIVATE -fsanitize=fuzzer,address,undefined)
    add_executable(fuzz_lidar ${FW}/test/fuzz/fuzz_lidar.cpp ${CORE_SRCS} sim_hal.cpp sim_lidar.cpp world_map.cpp map_upload.cpp input_file.cpp)
    target_include_directories(fuzz_lidar PRIVATE ${FW}/components/robot_core/include ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(fuzz_lidar PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_lidar PRIVATE -fsanitize=fuzzer,address,undefined)
    return()
endif()

find_package(GTest REQUIRED)
include(GoogleTest)
enable_testing()

add_executable(robot_tests ${TEST_SRCS})
target_link_libraries(robot_tests PRIVATE robot_core robot_crypto sim_hal GTest::gtest GTest::gtest_main)
target_compile_options(robot_tests PRIVATE ${WARNINGS})
gtest_discover_tests(robot_tests)

if(ROBOT_SANITIZE_TESTS)
    # The same core and tests again, instrumented: one ctest entry that runs them all.
    set(SAN -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_executable(robot_tests_sanitized ${TEST_SRCS} ${CORE_SRCS} sim_hal.cpp sim_lidar.cpp world_map.cpp map_upload.cpp input_file.cpp
                   ${FW}/components/robot_crypto/src/crypto.cpp)
    target_include_directories(robot_tests_sanitized PRIVATE ${FW}/components/robot_core/include
                               ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(robot_tests_sanitized PRIVATE ${WARNINGS} ${SAN} -g -O1)
    target_link_options(robot_tests_sanitized PRIVATE ${SAN})
    target_include_directories(robot_tests_sanitized PRIVATE ${FW}/components/robot_crypto/include)
    target_link_libraries(robot_tests_sanitized PRIVATE ${MBEDCRYPTO} GTest::gtest GTest::gtest_main)
    add_test(NAME sanitized.all_unit_tests COMMAND robot_tests_sanitized)
endif()
