// libFuzzer target: arbitrary bytes through the connection framer (newline or seed framing)
// into the robot's command parser. Byte 0xFF in the input stands for a pause of the client,
// which ends a seed-framed command; the bytes between are fed as separate reads.
#include <cstddef>
#include <cstdint>
#include <string>

#include "robot_core/robot.hpp"
#include "robot_core/seed_framer.hpp"
#include "sim_hal.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static robot::RobotConfig cfg;
    sim::SimWorld world(cfg, sim::MotorParams{}, 1);
    robot::Robot bot(cfg, world.left_motor, world.right_motor, world.left_encoder,
                     world.right_encoder, world.clock);
    robot::ConnectionFramer framer(cfg.max_line);
    auto sink = [&](std::string_view line, robot::FrameError e) {
        if (line.size() > cfg.max_line) __builtin_trap();
        robot::Reply r = e == robot::FrameError::None ? bot.handle(1, line) : robot::Robot::frame_error(e);
        if (r.text.empty() || r.text.find('\n') != std::string::npos) __builtin_trap();
        world.advance(20000);
        bot.control_step();
    };
    const char* p = reinterpret_cast<const char*>(data);
    std::size_t start = 0;
    for (std::size_t i = 0; i <= size; ++i) {
        if (i < size && data[i] != 0xFF) continue;
        framer.feed(p + start, i - start, sink);
        if (i < size) framer.pause(sink);
        start = i + 1;
    }
    framer.pause(sink);
    return 0;
}
