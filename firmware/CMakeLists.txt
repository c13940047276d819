# ESP-IDF 5.x project: `idf.py set-target esp32 build flash monitor` (see README.md).
# The host build of the same core is firmware/host (robot-sim and the unit tests).
cmake_minimum_required(VERSION 3.16)
include($ENV{IDF_PATH}/tools/cmake/project.cmake)
project(pathbot_robot)
