// libFuzzer target: arbitrary bytes through the connection framer (newline or seed framing),
// the auth gate and its sealed session (keyed when the first byte is odd) into the robot's
// command parser, with a parameter store (setParam, confirmParam, saveParams) and
// robot-sim's map upload (simMapBegin, simMapRow, simMapEnd) behind it. Byte 0xFF in the input stands for a pause of the client,
// which ends a seed-framed command; the bytes between are fed as separate reads.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "robot_core/auth.hpp"
#include "robot_core/robot.hpp"
#include "robot_core/param_store.hpp"
#include "robot_core/seed_framer.hpp"
#include "sim_commands.hpp"
#include "sim_hal.hpp"

namespace {

// Deterministic stand-in for Mbed TLS, so that the fuzzer can reach the authenticated and the
// sealed states: every MAC is 0x5a bytes, so "5a" * 32 is the right auth tag and "5a" * 16 the
// right tag of every sealed line (firmware/test/fuzz/seeds/ starts from there).
class FuzzCrypto : public robot::AuthCrypto {
public:
    void random(uint8_t* out, std::size_t n) override {
        for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<uint8_t>(counter_++);
    }
    bool mac(std::string_view key, std::string_view message, uint8_t* out) override {
        if (key.empty() || message.empty()) __builtin_trap();  // never a MAC of nothing
        for (std::size_t i = 0; i < kMacBytes; ++i) out[i] = 0x5a;
        return true;
    }
    bool equal(const uint8_t* a, const uint8_t* b, std::size_t n) override {
        return std::memcmp(a, b, n) == 0;
    }

private:
    unsigned counter_ = 0;
};

class MemoryParams : public robot::ParamStorage {
public:
    std::optional<std::string> read() override { return blob_; }
    bool write(const std::string& b) override {
        if (b.size() > robot::kMaxParamBlob) __builtin_trap();  // a blob the store could not hold
        blob_ = b;
        return true;
    }
    bool erase() override { return blob_.reset(), true; }

private:
    std::optional<std::string> blob_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static robot::RobotConfig cfg;
    sim::SimWorld world(cfg, sim::MotorParams{}, 1);
    robot::Robot bot(cfg, world.left_motor, world.right_motor, world.left_encoder,
                     world.right_encoder, world.clock);
    MemoryParams params;
    bot.set_param_storage(&params);
    sim::SimPositionFix fix(world, 1.0, 0.0, 1);
    sim::SimSession session{world, bot, fix};
    bot.set_extension([&session](int client, const robot::Words& w, robot::Reply& r) {
        // the map upload only: the other sim commands need robot-sim's running clock
        return w[0].rfind("simMap", 0) == 0 && sim::serve_sim_command(session, client, w, r);
    });
    FuzzCrypto crypto;
    const bool keyed = size > 0 && (data[0] & 1);
    robot::AuthGate gate(keyed ? "k" : "", &crypto);
    robot::ConnectionFramer framer(keyed ? robot::AuthGate::raw_limit(cfg.max_line) : cfg.max_line,
                                   !keyed);
    bool closed = false;
    uint64_t seq_in = 0;
    using V = robot::AuthGate::Verdict;
    auto sink = [&](std::string_view line, robot::FrameError e) {
        if (line.size() > robot::AuthGate::raw_limit(cfg.max_line)) __builtin_trap();
        if (closed) return;
        robot::Reply r;
        if (e != robot::FrameError::None) r = robot::Robot::frame_error(e);
        else {
            const bool was_sealed = gate.sealed();
            const auto g = gate.on_request(line);
            if (g.verdict == V::Serve) {
                if (g.body.size() > cfg.max_line) r = robot::Robot::frame_error(robot::FrameError::TooLong);
                else r = bot.handle(1, g.body);
                if (was_sealed) {  // only the next sealed line is served, and only its body
                    const std::string head = std::to_string(seq_in++) + " ";
                    if (line.rfind(head, 0) != 0 || line.size() != head.size() + 33 + g.body.size() ||
                        line.substr(line.size() - g.body.size()) != g.body)
                        __builtin_trap();
                }
            } else {
                r = {g.text, g.verdict == V::FailClose || g.verdict == V::Broken};
            }
            if (g.verdict == V::Authenticated && !gate.sealed()) __builtin_trap();
            const auto w = robot::split_words(g.body);
            if (!gate.authenticated() && g.verdict == V::Serve && !w.empty() && w[0] != "ping" &&
                w[0] != "help" && w[0] != "close")
                __builtin_trap();  // served before authentication
            if (!r.text.empty()) r.text = gate.outgoing(r.text);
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
