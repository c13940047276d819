// robot-sim: the firmware's core and TCP server on Linux, with simulated motors and encoders.
#include <asio.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include "robot_core/robot.hpp"
#include "robot_core/watchdog.hpp"
#include "key_file.hpp"
#include "lockstep.hpp"
#include "param_file.hpp"
#include "sim_commands.hpp"
#include "robot_crypto/crypto.hpp"
#include "robot_net/server.hpp"
#include "sim_hal.hpp"

namespace {

struct Options {
    std::string bind = "127.0.0.1";
    int port = 3333;
    double time_scale = 1.0;
    uint32_t seed = 1;
    bool quiet = false;
    int max_clients = 4;
    int idle_evict_ms = 10000;
    int auth_timeout_ms = 5000;
    std::string key_file;
    bool seed_framing = false;
    std::string map;
    double cell_size = 0.1;
    double radius = 0.07;
    double fix_interval = 0.0;
    double fix_sigma = 0.01;
    std::string state_dir;
    bool two_channel = false;
    bool lidar = true;
    bool ideal_wheels = false;
    bool scan_pace = false;
    bool gyro = false;
};

[[noreturn]] void usage(int code) {
    std::fprintf(code ? stderr : stdout,
                 "usage: robot-sim [--port P] [--bind ADDR] [--time-scale N] [--seed S] [--quiet]\n"
                 "                 [--max-clients N] [--idle-evict-ms MS] [--auth-timeout-ms MS]\n"
                 "                 [--key-file PATH]\n"
                 "                 [--seed-framing] [--map FILE [--cell-size M] [--radius M]]\n"
                 "                 [--lidar ld06|none] [--gyro] [--ideal-wheels] [--fix-interval S]\n"
                 "                 [--scan-pace]\n"
                 "  --port P        TCP port (default 3333; 0 picks a free one)\n"
                 "  --bind ADDR     address to listen on (default 127.0.0.1)\n"
                 "  --time-scale N  simulated time runs N times faster than real time (default 1)\n"
                 "  --seed S        seed of the motor and encoder noise (default 1)\n"
                 "  --max-clients N clients served at once (default 4)\n"
                 "  --idle-evict-ms MS  a full server evicts a client silent this long (default 10000)\n"
                 "  --auth-timeout-ms MS  with a key, a connection not authenticated this\n"
                 "                  long is closed (default 5000)\n"
                 "  --key-file PATH clients must authenticate with the key in PATH (one line;\n"
                 "                  docs/SECURITY.md); without it the link is open\n"
                 "  --seed-framing  serve the thesis's seed framing even with a key\n"
                 "  --map FILE      the true world: a MovingAI .map or pathbot grid text; the\n"
                 "                  robot, a disc, stops where it would touch a wall\n"
                 "  --cell-size M   metres per map cell (default 0.1)\n"
                 "  --radius M      the robot disc's radius (default 0.07)\n"
                 "  --lidar ld06|none  an LD06 lidar on the robot's UART (default ld06)\n"
                 "  --gyro          an MPU-6050 rate gyro on I2C (1.1 deg/s of bias, noise): the\n"
                 "                  heading follows it (default: none, as the thesis robot)\n"
                 "  --ideal-wheels  the true wheels are exactly as configured (default: the\n"
                 "                  radii 0.5 %% apart and the track 1.5 %% wider, uncalibrated)\n"
                 "  --fix-interval S  an oracle for tests: a pose fix (the true pose plus\n"
                 "                  noise) every S simulated seconds (default 0: none, as on\n"
                 "                  the real robot)\n"
                 "  --fix-sigma M   the fix's noise, metres (default 0.01)\n"
                 "  --scan-pace     with --time-scale over 1: simulated time waits while a\n"
                 "                  client that reads the lidar (getScan) is over 3 turns\n"
                 "                  behind, as a laptop at real time never is; released after\n"
                 "                  1 s unread\n"
                 "  --state-dir DIR keep the saved parameters (saveParams) in DIR/params.txt,\n"
                 "                  as the ESP32 keeps them in NVS (default: none, not kept)\n"
                 "  --encoder a|ab  channel A only, as the thesis robot (default), or A and B\n"
                 "                  (quadrature: the count knows the direction)\n"
                 "Prints 'LISTENING <port>' on stdout once it accepts connections.\n");
    std::exit(code);
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) usage(2);
            return argv[++i];
        };
        try {
            if (a == "--port") o.port = std::stoi(value());
            else if (a == "--bind") o.bind = value();
            else if (a == "--time-scale") o.time_scale = std::stod(value());
            else if (a == "--seed") o.seed = static_cast<uint32_t>(std::stoul(value()));
            else if (a == "--quiet") o.quiet = true;
            else if (a == "--max-clients") o.max_clients = std::stoi(value());
            else if (a == "--idle-evict-ms") o.idle_evict_ms = std::stoi(value());
            else if (a == "--auth-timeout-ms") o.auth_timeout_ms = std::stoi(value());
            else if (a == "--key-file") o.key_file = value();
            else if (a == "--seed-framing") o.seed_framing = true;
            else if (a == "--map") o.map = value();
            else if (a == "--cell-size") o.cell_size = std::stod(value());
            else if (a == "--radius") o.radius = std::stod(value());
            else if (a == "--fix-interval") o.fix_interval = std::stod(value());
            else if (a == "--fix-sigma") o.fix_sigma = std::stod(value());
            else if (a == "--ideal-wheels") o.ideal_wheels = true;
            else if (a == "--scan-pace") o.scan_pace = true;
            else if (a == "--gyro") o.gyro = true;
            else if (a == "--lidar") {
                const std::string l = value();
                if (l != "ld06" && l != "none") usage(2);
                o.lidar = l == "ld06";
            }
            else if (a == "--state-dir") o.state_dir = value();
            else if (a == "--encoder") {
                const std::string e = value();
                if (e != "a" && e != "ab") usage(2);
                o.two_channel = e == "ab";
            }
            else if (a == "--help" || a == "-h") usage(0);
            else usage(2);
        } catch (const std::exception&) {
            usage(2);
        }
    }
    if (o.port < 0 || o.port > 65535 || !(o.time_scale > 0 && o.time_scale <= 1000) ||
        o.max_clients < 1 || o.max_clients > 64 || o.idle_evict_ms < 0 ||
        o.auth_timeout_ms < 100 || o.auth_timeout_ms > 600000 ||
        !(o.cell_size > 0 && o.cell_size < 1000) || !(o.radius >= 0 && o.radius < 100) ||
        !(o.fix_interval >= 0 && o.fix_interval <= 3600) || !(o.fix_sigma >= 0 && o.fix_sigma <= 10))
        usage(2);
    return o;
}

}  // namespace

int main(int argc, char** argv) {
    const Options opt = parse(argc, argv);
    robot::RobotConfig cfg;
    cfg.max_clients = opt.max_clients;
    cfg.idle_evict_ms = static_cast<uint32_t>(opt.idle_evict_ms);
    cfg.auth_timeout_ms = static_cast<uint32_t>(opt.auth_timeout_ms);
    sim::SimWorld world(cfg, sim::MotorParams{}, opt.seed,
                        opt.ideal_wheels ? sim::WheelErrors::none() : sim::WheelErrors{});
    robot::Encoder& left_enc = opt.two_channel ? static_cast<robot::Encoder&>(world.left_quadrature)
                                               : world.left_encoder;
    robot::Encoder& right_enc = opt.two_channel ? static_cast<robot::Encoder&>(world.right_quadrature)
                                                : world.right_encoder;
    robot::Robot bot(cfg, world.left_motor, world.right_motor, left_enc, right_enc, world.clock);
    std::optional<sim::FileParamStorage> param_file;
    if (!opt.state_dir.empty()) {
        param_file.emplace(opt.state_dir);
        bot.set_param_storage(&*param_file);
        const robot::ParamLoad& load = bot.param_load();
        if (!load.error.empty())
            std::fprintf(stderr, "robot-sim: %s: %s; using the defaults\n", param_file->path().c_str(),
                         load.error.c_str());
        for (const auto& r : load.reset)
            std::fprintf(stderr, "robot-sim: %s: reset %s\n", param_file->path().c_str(), r.c_str());
    }
    robot::MotorWatchdog watchdog(static_cast<uint64_t>(cfg.watchdog_periods) * cfg.period_ms * 1000);
    watchdog.feed(world.clock.now_us());
    bot.set_battery_sensor(&world.battery);
    sim::SimPositionFix fix(world, opt.fix_interval, opt.fix_sigma, opt.seed + 1);
    bot.set_position_fix(&fix);
    sim::SimSession sim{world, bot, fix};
    sim.two_channel = opt.two_channel;
    sim.time_scale = opt.time_scale;
    // simTruePose T_US; a jump of the true robot (setPose, simKidnap) starts it again
    bot.set_pose_hook([&sim](const robot::Pose& p) { sim.place_true(p); });
    if (opt.lidar) bot.set_lidar(&world.lidar);
    if (opt.gyro) bot.set_gyro(&world.gyro);
    // Each control step runs on the io thread, when the simulated clock reaches it.
    uint64_t last_step_us = world.clock.now_us();
    auto control_step = [&] {
        const uint64_t now = world.clock.now_us();
        if (now == last_step_us) return;  // this instant's step already ran
        sim.stats.add(static_cast<double>(now - last_step_us) / 1000.0);
        last_step_us = now;
        // one collision per contact: touches while already stopped against the wall are chatter
        if (world.take_collisions() > 0 && bot.state() != robot::State::Blocked) bot.collided();
        const uint64_t froze = sim.clock ? sim.clock->take_freeze() : 0;  // the task watchdog's reset
        sim.watchdog_trips += (robot::run_period(bot, watchdog, now, static_cast<uint32_t>(froze)) ? 1 : 0) +
                              (froze > 0 ? 1 : 0);
        sim.true_history.push(now, world.true_pose());
        sim.turns.store(bot.lidar() && bot.lidar()->has_scan() ? bot.lidar()->scan().seq : 0);
        sim.xtrack.step(bot, world.true_pose(), now);
    };
    if (!opt.map.empty()) {
        try {
            world.set_world(std::make_shared<sim::WorldMap>(sim::WorldMap::load(opt.map, opt.cell_size)),
                            opt.radius);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "robot-sim: %s\n", e.what());
            return 2;
        }
    }
    sim.control_step = control_step;
    bot.set_extension([&sim](int client, const robot::Words& w, robot::Reply& r) {
        return sim::serve_sim_command(sim, client, w, r);
    });
    bot.set_disconnect_hook([&sim](int client) { sim.upload.release(client); });
    if (!opt.quiet) bot.set_log([](std::string_view line) {
        std::fprintf(stderr, "robot-sim: %.*s\n", static_cast<int>(line.size()), line.data());
    });

    robot_crypto::PlatformCrypto crypto;
    robot_net::AuthSettings auth{{}, opt.seed_framing, &crypto};
    if (!opt.key_file.empty()) {
        try {
            auth.key = sim::read_key_file(opt.key_file);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "robot-sim: %s\n", e.what());
            return 2;
        }
    }
    asio::io_context io;
    std::unique_ptr<robot_net::Server> server;
    try {
        server = std::make_unique<robot_net::Server>(io, bot, cfg, opt.bind,
                                                     static_cast<uint16_t>(opt.port), auth);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "robot-sim: cannot listen on %s:%d: %s\n", opt.bind.c_str(), opt.port, e.what());
        return 1;
    }
    sim::LockStep clock(world, watchdog, opt.time_scale, cfg.period_ms, [&] {
        asio::post(io, [&] {
            control_step();
            sim.clock->step_done();
        });
    });
    sim.clock = &clock;
    if (opt.scan_pace) clock.set_hold([&sim, &bot] { return sim.scan_behind(bot.served_turn()); });

    asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](std::error_code, int) {
        server->close_all();
        io.stop();
    });

    std::printf("LISTENING %u\n", server->port());
    std::fflush(stdout);
    if (!opt.quiet)
        std::fprintf(stderr, "robot-sim: listening on %s:%u, time scale %g, auth %s\n",
                     opt.bind.c_str(), server->port(), opt.time_scale, auth.key.empty() ? "off" : "on");
    io.run();
    return 0;
}
