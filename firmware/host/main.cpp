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
#include "cross_track.hpp"
#include "key_file.hpp"
#include "lockstep.hpp"
#include "map_upload.hpp"
#include "param_file.hpp"
#include "sim_faults.hpp"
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
    bool gyro = false;
};

[[noreturn]] void usage(int code) {
    std::fprintf(code ? stderr : stdout,
                 "usage: robot-sim [--port P] [--bind ADDR] [--time-scale N] [--seed S] [--quiet]\n"
                 "                 [--max-clients N] [--idle-evict-ms MS] [--auth-timeout-ms MS]\n"
                 "                 [--key-file PATH]\n"
                 "                 [--seed-framing] [--map FILE [--cell-size M] [--radius M]]\n"
                 "                 [--lidar ld06|none] [--gyro] [--ideal-wheels] [--fix-interval S]\n"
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

struct PeriodStats {
    uint64_t count = 0;
    double sum = 0, min = 1e9, max = 0;
    void add(double ms) {
        ++count;
        sum += ms;
        min = std::min(min, ms);
        max = std::max(max, ms);
    }
};

// simMapBegin W H CELL [RADIUS], simMapRow Y X HEX, simMapEnd (map_upload.hpp).
robot::Reply map_command(sim::MapUpload& upload, sim::SimWorld& world,
                         const std::vector<std::string_view>& w) {
    std::vector<double> n;
    const std::size_t numbers = w[0] == "simMapRow" ? 2 : w.size() - 1;
    for (std::size_t i = 1; i <= numbers && i < w.size(); ++i) {
        const auto v = robot::parse_number(w[i]);
        if (!v) return robot::Reply::error("bad number: " + std::string(w[i].substr(0, 32)));
        n.push_back(*v);
    }
    std::string err;
    if (w[0] == "simMapBegin") {
        if (w.size() != 4 && w.size() != 5)
            return robot::Reply::error("wrong number of arguments: simMapBegin takes W H CELL [RADIUS]");
        err = upload.begin(n[0], n[1], n[2], w.size() == 5 ? n[3] : world.radius());
    } else if (w[0] == "simMapRow") {
        if (w.size() != 4) return robot::Reply::error("wrong number of arguments: simMapRow takes Y X HEX");
        err = upload.row(n[0], n[1], w[3]);
    } else {
        if (w.size() != 1) return robot::Reply::error("wrong number of arguments: simMapEnd takes 0");
        auto map = upload.finish(err);
        if (map) world.set_world(std::move(map), upload.radius());
    }
    return err.empty() ? robot::Reply::ok() : robot::Reply::error(err);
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
    PeriodStats stats;
    uint64_t watchdog_trips = 0;
    // simTruePose T_US; a jump of the true robot (setPose, simKidnap) starts it again, so
    // that no pose is interpolated across the jump
    robot::PoseHistory true_history;
    auto place_true = [&](const robot::Pose& p) {
        world.set_true_pose(p);
        true_history = robot::PoseHistory{};
        true_history.push(world.clock.now_us(), world.true_pose());
    };
    bot.set_pose_hook(place_true);
    bot.set_battery_sensor(&world.battery);
    sim::SimPositionFix fix(world, opt.fix_interval, opt.fix_sigma, opt.seed + 1);
    bot.set_position_fix(&fix);
    if (opt.lidar) bot.set_lidar(&world.lidar);
    if (opt.gyro) bot.set_gyro(&world.gyro);
    sim::LockStep* clock_ptr = nullptr;  // set once the clock runs, before io.run()
    // Each control step runs on the io thread, when the simulated clock reaches it.
    uint64_t last_step_us = world.clock.now_us();
    sim::CrossTrack xtrack;
    auto control_step = [&] {
        const uint64_t now = world.clock.now_us();
        if (now == last_step_us) return;  // this instant's step already ran
        stats.add(static_cast<double>(now - last_step_us) / 1000.0);
        last_step_us = now;
        // one collision per contact: touches while already stopped against the wall are chatter
        if (world.take_collisions() > 0 && bot.state() != robot::State::Blocked) bot.collided();
        if (watchdog.step_ran(now)) {
            ++watchdog_trips;
            bot.watchdog_tripped(static_cast<uint32_t>(watchdog.late_us() / 1000));  // the gap, in ms
        }
        if (const uint64_t froze = clock_ptr ? clock_ptr->take_freeze() : 0) {
            ++watchdog_trips;  // the task watchdog's reset, modelled: motors already stopped
            bot.watchdog_tripped(static_cast<uint32_t>(froze));
        }
        bot.control_step();
        true_history.push(now, world.true_pose());
        xtrack.step(bot, world.true_pose(), now);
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
    sim::MapUpload upload;
    bot.set_extension([&](const std::vector<std::string_view>& w, robot::Reply& r) {
        if (w[0] == "simTruePose") {
            // now, or at robot time T_US of the last 12.8 s (to measure a scan's estimate)
            std::optional<robot::Pose> p;
            if (w.size() == 1) p = world.true_pose();
            else if (w.size() == 2) {
                const auto t = robot::parse_number(w[1]);
                if (t && *t >= 0 && *t <= 1.8e19) p = true_history.at(static_cast<uint64_t>(*t));
            }
            if (w.size() > 2) r = robot::Reply::error("wrong number of arguments: simTruePose takes [T_US]");
            else if (!p)
                r = robot::Reply::error("out of range: simTruePose T_US is not in the last 12.8 s "
                                        "(nor before the robot was last placed)");
            else r = {robot::fmt(p->x) + " " + robot::fmt(p->y) + " " + robot::fmt(p->theta)};
            return true;
        }
        if (w[0] == "simKidnap") {
            // the true robot is carried elsewhere; its odometry is not told
            double v[3];
            bool ok = w.size() == 4;
            for (int i = 0; ok && i < 3; ++i) {
                const auto n = robot::parse_number(w[i + 1]);
                ok = n.has_value() && std::fabs(*n) <= 1e5;
                if (ok) v[i] = *n;
            }
            const auto map = world.world();
            if (!ok) r = robot::Reply::error("out of range: simKidnap takes X Y THETA (|x|,|y| <= 100000 m)");
            else if (map && map->disc_hits(v[0], v[1], world.radius()))
                r = robot::Reply::error("out of range: simKidnap would put the robot in a wall");
            else {
                place_true({v[0], v[1], robot::normalize_angle(v[2])});
                r = robot::Reply::ok();
            }
            return true;
        }
        if (w[0] == "simStall") {
            // block this (the io and control) thread; physics and watchdog go on
            const auto ms = w.size() == 2 ? robot::parse_number(w[1]) : std::nullopt;
            if (!ms || *ms < 0 || *ms > 10000 || *ms != std::floor(*ms))
                r = robot::Reply::error("out of range: simStall takes whole milliseconds 0..10000");
            else {
                clock_ptr->stall(static_cast<uint64_t>(*ms) * 1000);
                control_step();  // the task, running again, does its late step at once
                r = robot::Reply::ok();
            }
            return true;
        }
        if (w[0] == "simBattery") {
            // set the pack's charge by its open-circuit voltage (the 4S range, 12.8..16.8 V)
            const auto v = w.size() == 2 ? robot::parse_number(w[1]) : std::nullopt;
            if (!v || *v < 12.0 || *v > 16.8)
                r = robot::Reply::error("out of range: simBattery takes volts 12.0..16.8");
            else {
                world.battery.set_open_circuit(*v);
                r = robot::Reply::ok();
            }
            return true;
        }
        if (w[0] == "simScan") {
            // N rays over FOV degrees around the true heading, up to RANGE metres
            double v[3];
            const bool ok = w.size() == 4 && [&] {
                for (int i = 0; i < 3; ++i) {
                    auto n = robot::parse_number(w[i + 1]);
                    if (!n) return false;
                    v[i] = *n;
                }
                return true;
            }();
            if (!ok || v[0] < 1 || v[0] > 360 || v[0] != std::floor(v[0]) || !(v[1] > 0 && v[1] <= 360) ||
                !(v[2] > 0 && v[2] <= 100))
                r = robot::Reply::error("out of range: simScan takes N (1..360) FOV (0..360 deg) RANGE (0..100 m)");
            else if (const auto map = world.world(); !map)
                r = robot::Reply::error("no map: start robot-sim with --map FILE or send one (simMapBegin)");
            else {
                const auto p = world.true_pose();
                const int n = static_cast<int>(v[0]);
                const double span = v[1] * 3.14159265358979323846 / 180.0;
                std::string out;
                for (int i = 0; i < n; ++i) {
                    const double a = n == 1 ? p.theta
                                   : v[1] >= 360 ? p.theta + span * i / n
                                                 : p.theta - span / 2 + span * i / (n - 1);
                    out += (i ? " " : "") + robot::fmt(map->cast(p.x, p.y, a, v[2]));
                }
                r = {out};
            }
            return true;
        }
        if (w[0] == "simMapBegin" || w[0] == "simMapRow" || w[0] == "simMapEnd") {
            r = map_command(upload, world, w);
            return true;
        }
        if (w[0] == "simFault") {
            r = sim::fault_command(world.faults, opt.two_channel, w);
            return true;
        }
        if (w[0] == "simLeds") {
            r = w.size() == 1 ? robot::Reply{robot::describe(bot.leds(), bot.led_pattern())}
                              : robot::Reply::error("wrong number of arguments: simLeds takes 0");
            return true;
        }
        if (w[0] == "simWifi") {
            if (w.size() != 2 || (w[1] != "up" && w[1] != "down"))
                r = robot::Reply::error("out of range: simWifi takes up or down");
            else {
                bot.set_network(false, w[1] == "up");
                r = robot::Reply::ok();
            }
            return true;
        }
        if (w[0] == "simStats") {
            if (w.size() > 2 || (w.size() == 2 && w[1] != "reset")) {
                r = robot::Reply::error("out of range: simStats takes nothing or reset");
                return true;
            }
            const double mean = stats.count ? stats.sum / stats.count : 0.0;
            r = {"steps=" + std::to_string(stats.count) + " period_ms_mean=" + robot::fmt(mean) +
                 " period_ms_min=" + robot::fmt(stats.count ? stats.min : 0.0) +
                 " period_ms_max=" + robot::fmt(stats.max) + " time_scale=" + robot::fmt(opt.time_scale) +
                 " watchdog_trips=" + std::to_string(watchdog_trips) +
                 " skipped_steps=" + std::to_string(clock_ptr->skipped_steps()) +
                 " sim_s=" + robot::fmt((world.clock.now_us() - 1'000'000) / 1e6) +
                 " real_s=" + robot::fmt(clock_ptr->real_seconds()) +
                 " behind_ms=" + robot::fmt(clock_ptr->behind_ms()) +
                 " xtrack_max_m=" + robot::fmt(xtrack.max()) +
                 " xtrack_x=" + robot::fmt(xtrack.at().x) + " xtrack_y=" + robot::fmt(xtrack.at().y) +
                 " run_s=" + robot::fmt(xtrack.run_seconds()) +
                 " fixes=" + std::to_string(fix.fixes()) +
                 " lidar_packets=" + std::to_string(world.lidar.packets()) +
                 " lidar_overflow=" + std::to_string(world.lidar.overflowed()) +
                 " battery_ocv=" + robot::fmt(world.battery.open_circuit()) +
                 " battery_a=" + robot::fmt(world.battery.current()) +
                 " battery_charge=" + robot::fmt(world.battery.charge())};
            if (w.size() == 2 && w[1] == "reset") {
                stats = PeriodStats{};
                xtrack.reset();
            }
            return true;
        }
        return false;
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
            clock_ptr->step_done();
        });
    });
    clock_ptr = &clock;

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
