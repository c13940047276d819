#include "robot_core/robot.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace robot {

namespace {

constexpr const char* kHelp =
    "commands: ping getRadialEngineSpeed setMode(manual|auto) setWheelRadialSpeed(F) "
    "forward backwards turnLeft turnRight noMovment stop setSpeed(L,R) setPose(X,Y,THETA) "
    "getPose path(clear|add X Y|start) getStatus setDeadman(MS) help close";

struct Arity {
    std::string_view name;
    std::size_t args;
};

// Commands with a fixed number of arguments; path is checked on its own.
constexpr Arity kArity[] = {
    {"ping", 0}, {"getRadialEngineSpeed", 0}, {"setMode", 1}, {"setWheelRadialSpeed", 1},
    {"forward", 0}, {"backwards", 0}, {"turnLeft", 0}, {"turnRight", 0}, {"noMovment", 0},
    {"stop", 0}, {"setSpeed", 2}, {"setPose", 3}, {"getPose", 0}, {"getStatus", 0},
    {"setDeadman", 1}, {"help", 0}, {"close", 0},
};

// Parses w[first], w[first + 1], ... into out[0..n); on failure, the error reply.
std::optional<Reply> parse_numbers(const std::vector<std::string_view>& w, std::size_t first,
                                   std::size_t n, double* out) {
    for (std::size_t i = 0; i < n; ++i) {
        auto v = parse_number(w[first + i]);
        if (!v) return Reply::error("bad number: " + std::string(w[first + i].substr(0, 32)));
        out[i] = *v;
    }
    return std::nullopt;
}

}  // namespace

const char* to_string(Mode m) { return m == Mode::Manual ? "manual" : "auto"; }

const char* to_string(State s) {
    switch (s) {
        case State::Idle: return "idle";
        case State::Driving: return "driving";
        case State::Arrived: return "arrived";
        case State::Stopped: return "stopped";
    }
    return "idle";
}

Robot::Robot(const RobotConfig& cfg, MotorOutput& left, MotorOutput& right, Encoder& left_enc,
             Encoder& right_enc, Clock& clock)
    : cfg_(cfg), clock_(clock), left_(cfg, left, left_enc), right_(cfg, right, right_enc),
      odom_(cfg.wheel_radius_m, cfg.track_width_m, cfg.ticks_per_rev()),
      drive_{cfg.wheel_radius_m, cfg.track_width_m},
      manual_speed_(std::min(cfg.default_manual_speed, cfg.max_wheel_speed)),
      deadman_ms_(cfg.deadman_ms), last_step_us_(clock.now_us()) {
    FollowerParams& fp = follower_.params();
    fp.cruise = cfg.follower_speed;
    fp.waypoint_tolerance = cfg.waypoint_tolerance;
    fp.goal_tolerance = cfg.goal_tolerance;
    left_.stop();
    right_.stop();
}

Reply Robot::frame_error(FrameError e) {
    if (e == FrameError::TooLong) return Reply::error("line too long");
    return Reply::error("invalid character");
}

Reply Robot::handle(int client, std::string_view line) {
    const auto words = split_words(line);
    if (words.empty()) return Reply::error("empty line");
    for (const auto& a : kArity) {
        if (a.name == words[0] && words.size() - 1 != a.args) {
            return Reply::error("wrong number of arguments: " + std::string(a.name) + " takes " +
                                std::to_string(a.args));
        }
    }
    return dispatch(client, words);
}

Reply Robot::dispatch(int client, const std::vector<std::string_view>& w) {
    const std::string_view cmd = w[0];
    if (cmd == "ping") return {"pong"};
    if (cmd == "help") return {kHelp};
    if (cmd == "close") return {"ok", true};
    if (cmd == "getRadialEngineSpeed") return {fmt(left_.speed()) + " " + fmt(right_.speed())};
    if (cmd == "getPose") {
        const Pose& p = odom_.pose();
        return {fmt(p.x) + " " + fmt(p.y) + " " + fmt(p.theta)};
    }
    if (cmd == "getStatus") return {status()};
    if (cmd == "stop") {
        stop_all();
        return Reply::ok();
    }
    if (cmd == "setMode") {
        if (w[1] == "manual") set_mode(Mode::Manual);
        else if (w[1] == "auto") set_mode(Mode::Auto);
        else return Reply::error("out of range: setMode takes manual or auto");
        return Reply::ok();
    }
    double v[3];
    if (cmd == "setDeadman") {
        if (auto err = parse_numbers(w, 1, 1, v)) return *err;
        if (v[0] < 0 || v[0] > 60000 || v[0] != std::floor(v[0]))
            return Reply::error("out of range: setDeadman takes whole milliseconds 0..60000");
        deadman_ms_ = static_cast<uint32_t>(v[0]);
        return Reply::ok();
    }
    if (cmd == "setPose") {
        if (auto err = parse_numbers(w, 1, 3, v)) return *err;
        if (std::fabs(v[0]) > 1e5 || std::fabs(v[1]) > 1e5 || std::fabs(v[2]) > 1e3)
            return Reply::error("out of range: setPose takes |x|,|y| <= 100000 m and |theta| <= 1000 rad");
        odom_.set_pose({v[0], v[1], v[2]});
        if (pose_hook_) pose_hook_(odom_.pose());
        return Reply::ok();
    }
    if (cmd == "setWheelRadialSpeed") {
        if (auto err = parse_numbers(w, 1, 1, v)) return *err;
        if (v[0] < 0) return Reply::error("out of range: setWheelRadialSpeed takes a speed >= 0");
        manual_speed_ = std::min(v[0], cfg_.max_wheel_speed);
        return Reply::ok();
    }
    if (cmd == "path") return path_command(w);
    if (cmd == "forward") return manual_drive(client, manual_speed_, manual_speed_);
    if (cmd == "backwards") return manual_drive(client, -manual_speed_, -manual_speed_);
    // turnLeft: right wheel forward, left back (heading turns towards -y)
    if (cmd == "turnLeft") return manual_drive(client, -manual_speed_, manual_speed_);
    if (cmd == "turnRight") return manual_drive(client, manual_speed_, -manual_speed_);
    if (cmd == "noMovment") return manual_drive(client, 0.0, 0.0);
    if (cmd == "setSpeed") {
        if (auto err = parse_numbers(w, 1, 2, v)) return *err;
        return manual_drive(client, v[0], v[1]);
    }
    if (extension_) {
        Reply r;
        if (extension_(w, r)) return r;
    }
    return Reply::error("unknown command: " + std::string(cmd.substr(0, 40)));
}

Reply Robot::manual_drive(int client, double left, double right) {
    if (mode_ != Mode::Manual) return Reply::error("wrong mode: manual drive needs setMode manual");
    left_.set_target(left);
    right_.set_target(right);
    const bool moving = left_.target() != 0.0 || right_.target() != 0.0;
    state_ = moving ? State::Driving : State::Idle;
    motion_owner_ = moving ? client : -1;
    last_manual_us_ = clock_.now_us();
    return Reply::ok();
}

Reply Robot::path_command(const std::vector<std::string_view>& w) {
    if (w.size() < 2) return Reply::error("wrong number of arguments: path takes clear, add X Y or start");
    const std::string_view sub = w[1];
    if (sub == "clear") {
        if (w.size() != 2) return Reply::error("wrong number of arguments: path clear takes 0");
        if (mode_ == Mode::Auto) {
            left_.stop();
            right_.stop();
            state_ = State::Idle;
        }
        follower_.clear();
        return Reply::ok();
    }
    if (sub == "add") {
        if (w.size() != 4) return Reply::error("wrong number of arguments: path add takes 2");
        double xy[2];
        if (auto err = parse_numbers(w, 2, 2, xy)) return *err;
        if (std::fabs(xy[0]) > 1e5 || std::fabs(xy[1]) > 1e5)
            return Reply::error("out of range: path add takes |x|,|y| <= 100000 m");
        if (follower_.size() >= cfg_.max_waypoints)
            return Reply::error("out of range: path holds at most " + std::to_string(cfg_.max_waypoints) +
                                " waypoints");
        if (state_ == State::Driving && mode_ == Mode::Auto)
            return Reply::error("wrong mode: path add while driving; send path clear first");
        follower_.add({xy[0], xy[1]});
        if (state_ == State::Arrived) state_ = State::Idle;
        return Reply::ok();
    }
    if (sub == "start") {
        if (w.size() != 2) return Reply::error("wrong number of arguments: path start takes 0");
        if (mode_ != Mode::Auto) return Reply::error("wrong mode: path start needs setMode auto");
        if (follower_.size() == 0) return Reply::error("empty path: add waypoints first");
        follower_.restart();
        state_ = State::Driving;
        return Reply::ok();
    }
    return Reply::error("out of range: path takes clear, add or start");
}

void Robot::set_mode(Mode m) {
    if (m == mode_) return;
    left_.stop();
    right_.stop();
    mode_ = m;
    motion_owner_ = -1;
    state_ = State::Idle;
}

void Robot::stop_all() {
    left_.stop();
    right_.stop();
    follower_.clear();
    motion_owner_ = -1;
    if (state_ == State::Driving) state_ = State::Stopped;
}

void Robot::client_disconnected(int client) {
    if (mode_ == Mode::Manual && motion_owner_ == client) {
        left_.stop();
        right_.stop();
        motion_owner_ = -1;
        state_ = State::Stopped;
    }
}

void Robot::control_step() {
    const uint64_t now = clock_.now_us();
    double dt = static_cast<double>(now - last_step_us_) * 1e-6;
    last_step_us_ = now;
    if (dt <= 0) dt = cfg_.period_ms * 1e-3;
    odom_.update(left_.sense(dt), right_.sense(dt));
    if (mode_ == Mode::Manual && state_ == State::Driving && deadman_ms_ > 0 &&
        now - last_manual_us_ > static_cast<uint64_t>(deadman_ms_) * 1000) {
        left_.stop();
        right_.stop();
        motion_owner_ = -1;
        state_ = State::Stopped;
    }
    if (mode_ == Mode::Auto && state_ == State::Driving) {
        const Twist t = follower_.step(odom_.pose());
        if (follower_.arrived()) {
            left_.stop();
            right_.stop();
            state_ = State::Arrived;
        } else {
            const WheelSpeeds s = limit(drive_.to_wheels(t), cfg_.max_wheel_speed);
            left_.set_target(s.left);
            right_.set_target(s.right);
        }
    }
    left_.actuate(dt);
    right_.actuate(dt);
}

std::string Robot::status() const {
    const Pose& p = odom_.pose();
    std::string s = "mode=" + std::string(to_string(mode_)) + " state=" + to_string(state_) +
                    " wp=" + std::to_string(std::min(follower_.index(), follower_.size())) +
                    " wps=" + std::to_string(follower_.size()) +
                    " deadman=" + std::to_string(deadman_ms_) +
                    " speed=" + fmt(manual_speed_) +
                    " left=" + fmt(left_.speed()) + " right=" + fmt(right_.speed()) +
                    " x=" + fmt(p.x) + " y=" + fmt(p.y) + " theta=" + fmt(p.theta) +
                    " clients=" + std::to_string(clients_);
    return s;
}

}  // namespace robot
