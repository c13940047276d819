// libFuzzer target: arbitrary bytes through the line framer into the robot's command parser.
#include <cstddef>
#include <cstdint>
#include <string>

#include "robot_core/line_framer.hpp"
#include "robot_core/robot.hpp"
#include "sim_hal.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static robot::RobotConfig cfg;
    sim::SimWorld world(cfg, sim::MotorParams{}, 1);
    robot::Robot bot(cfg, world.left_motor, world.right_motor, world.left_encoder,
                     world.right_encoder, world.clock);
    robot::LineFramer framer(cfg.max_line);
    std::size_t replies = 0;
    framer.feed(reinterpret_cast<const char*>(data), size,
                [&](std::string_view line, robot::FrameError e) {
                    robot::Reply r = e == robot::FrameError::None ? bot.handle(1, line)
                                                                 : robot::Robot::frame_error(e);
                    if (r.text.empty() || r.text.find('\n') != std::string::npos) __builtin_trap();
                    ++replies;
                    world.advance(20000);
                    bot.control_step();
                });
    return 0;
}
