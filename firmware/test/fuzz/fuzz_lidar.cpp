// libFuzzer target: arbitrary bytes on the lidar's UART, read by the core as on the ESP32,
// in reads of the sizes the input's first bytes give, while the robot drives and the clock
// runs. No input may crash it, hang it, or make a turn with a beam past 12 m.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "robot_core/lidar.hpp"
#include "robot_core/robot.hpp"
#include "sim_hal.hpp"

namespace {

// The input as a UART: each control step gets the next chunk.
class FuzzUart : public robot::ByteSource {
public:
    FuzzUart(const uint8_t* d, std::size_t n) : d_(d), n_(n) {}
    std::size_t read(uint8_t* out, std::size_t max) override {
        const std::size_t k = std::min({max, n_ - at_, chunk_});
        std::memcpy(out, d_ + at_, k);
        at_ += k;
        chunk_ = 0;  // one chunk a step
        return k;
    }
    void next_step(std::size_t chunk) { chunk_ = chunk; }
    bool done() const { return at_ >= n_; }

private:
    const uint8_t* d_;
    std::size_t n_, at_ = 0, chunk_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static robot::RobotConfig cfg;
    sim::SimWorld world(cfg, sim::MotorParams{}, 1, sim::WheelErrors::none());
    robot::Robot bot(cfg, world.left_motor, world.right_motor, world.left_encoder,
                     world.right_encoder, world.clock);
    FuzzUart uart(data, size);
    bot.set_lidar(&uart);
    bot.handle(1, "setDeadman 0");
    bot.handle(1, "setSpeed 3 -2");
    for (int step = 0; step < 4000 && !uart.done(); ++step) {
        const std::size_t chunk = 1 + (size ? data[step % size] : 0) * 16;
        uart.next_step(chunk);
        world.advance(cfg.period_ms * 1000ull);
        bot.control_step();
        if (bot.lidar()->has_scan())
            for (uint16_t mm : bot.lidar()->scan().range_mm)
                if (mm > robot::kLd06MaxRangeMm) __builtin_trap();
        (void)bot.handle(1, "getScan");
    }
    return 0;
}
