// libFuzzer target: arbitrary bytes through the connection framer (newline or seed framing)
// and the auth gate (keyed when the first byte is odd) into the robot's command parser. Byte 0xFF in the input stands for a pause of the client,
// which ends a seed-framed command; the bytes between are fed as separate reads.
#include <cstddef>
#include <cstdint>
#include <string>

#include "robot_core/auth.hpp"
#include "robot_core/robot.hpp"
#include "robot_core/seed_framer.hpp"
#include "sim_hal.hpp"

namespace {

// Deterministic stand-in for Mbed TLS, so that the fuzzer can reach the authenticated state:
// the digest "5a" * 32 is the right one.
class FuzzCrypto : public robot::AuthCrypto {
public:
    void random(uint8_t* out, std::size_t n) override {
        for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<uint8_t>(counter_++);
    }
    bool verify(std::string_view, std::string_view message, const uint8_t* mac) override {
        if (message.size() != 2 * robot::AuthGate::kNonceBytes) __builtin_trap();
        for (std::size_t i = 0; i < kMacBytes; ++i)
            if (mac[i] != 0x5a) return false;
        return true;
    }

private:
    unsigned counter_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static robot::RobotConfig cfg;
    sim::SimWorld world(cfg, sim::MotorParams{}, 1);
    robot::Robot bot(cfg, world.left_motor, world.right_motor, world.left_encoder,
                     world.right_encoder, world.clock);
    FuzzCrypto crypto;
    const bool keyed = size > 0 && (data[0] & 1);
    robot::AuthGate gate(keyed ? "k" : "", &crypto);
    robot::ConnectionFramer framer(cfg.max_line, !keyed);
    bool closed = false;
    auto sink = [&](std::string_view line, robot::FrameError e) {
        if (line.size() > cfg.max_line) __builtin_trap();
        if (closed) return;
        robot::Reply r;
        if (e != robot::FrameError::None) r = robot::Robot::frame_error(e);
        else {
            const auto g = gate.on_request(line);
            if (g.verdict == robot::AuthGate::Verdict::Serve) r = bot.handle(1, line);
            else r = {g.text, g.verdict == robot::AuthGate::Verdict::FailClose};
            const auto w = robot::split_words(line);
            if (!gate.authenticated() && g.verdict == robot::AuthGate::Verdict::Serve &&
                !w.empty() && w[0] != "ping" && w[0] != "help" && w[0] != "close")
                __builtin_trap();  // served before authentication
        }
        closed = r.close;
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
