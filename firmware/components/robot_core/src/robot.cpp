#include "robot_core/robot.hpp"

#include "robot_core/commands.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace robot {

const char* to_string(Mode m) { return m == Mode::Manual ? "manual" : "auto"; }

const char* to_string(State s) {
    switch (s) {
        case State::Idle: return "idle";
        case State::Driving: return "driving";
        case State::Arrived: return "arrived";
        case State::Stopped: return "stopped";
        case State::Fault: return "fault";
        case State::Blocked: return "blocked";
        case State::Testing: return "testing";
    }
    return "idle";
}

Robot::Robot(const RobotConfig& cfg, MotorOutput& left, MotorOutput& right, Encoder& left_enc,
             Encoder& right_enc, Clock& clock)
    : defaults_(cfg), cfg_(cfg), clock_(clock), left_(cfg_, left, left_enc), right_(cfg_, right, right_enc),
      odom_(cfg.wheel_radius_left_m, cfg.track_width_m, cfg.ticks_per_rev()),
      drive_{cfg.wheel_radius_left_m, cfg.wheel_radius_right_m, cfg.track_width_m},
      manual_speed_(std::min(cfg.default_manual_speed, cfg.max_wheel_speed)),
      last_step_us_(clock.now_us()), battery_(cfg_) {
    reconfigure(cfg);
    left_.stop();
    right_.stop();
    history_.push(last_step_us_, odom_.raw());
}

void Robot::reconfigure(const RobotConfig& cfg) {
    // the session's setWheelRadialSpeed stands until manual_speed itself is set
    const bool new_manual = cfg.default_manual_speed != cfg_.default_manual_speed;
    cfg_ = cfg;
    left_.set_gains(cfg_.pid);
    right_.set_gains(cfg_.pid);
    odom_.set_geometry(cfg_.wheel_radius_left_m, cfg_.wheel_radius_right_m, cfg_.track_width_m);
    drive_ = {cfg_.wheel_radius_left_m, cfg_.wheel_radius_right_m, cfg_.track_width_m};
    FollowerParams& fp = follower_.params();
    fp.cruise = cfg_.follower_speed;
    fp.spot_yaw_rate = cfg_.follower_turn_rate;
    fp.max_yaw_rate = cfg_.follower_max_yaw;
    fp.waypoint_tolerance = cfg_.waypoint_tolerance;
    fp.goal_tolerance = cfg_.goal_tolerance;
    manual_speed_ = std::min(new_manual ? cfg_.default_manual_speed : manual_speed_, cfg_.max_wheel_speed);
}

Reply Robot::frame_error(FrameError e) {
    if (e == FrameError::TooLong) return Reply::error("line too long");
    return Reply::error("invalid character");
}

Reply Robot::handle(int client, std::string_view line) {
    const auto words = split_words(line);
    if (words.empty()) return Reply::error("empty line");
    if (seed_clients_.count(client)) return seed_handle(client, words);
    const Command* c = find_command(words[0]);  // once a request
    if (c != nullptr && c->run != nullptr && c->args != kAnyArgs && words.size() - 1 != std::size_t(c->args))
        return Reply::error("wrong number of arguments: " + std::string(words[0]) + " takes " + std::to_string(c->args));
    return dispatch(client, words, c);
}

Reply Robot::dispatch(int client, const std::vector<std::string_view>& w, const Command* c) {
    if (c != nullptr && c->run != nullptr) return c->run(*this, client, w);
    if (extension_) {
        Reply r;
        if (extension_(client, w, r)) return r;
    }
    return Reply::error("unknown command: " + std::string(w[0].substr(0, 40)));
}

std::optional<std::string> Robot::motion_refused(Motion kind) const {
    if (fault_ != WheelFault::None) return "fault: " + fault_reason_ + " (check the wheel, then clearFault)";
    const BatteryLevel b = battery_.level();
    if (kind == Motion::Path && (b == BatteryLevel::Low || b == BatteryLevel::Cutoff)) return "low battery";
    if (b == BatteryLevel::Cutoff) return std::string("battery cutoff: charge the pack");
    return std::nullopt;
}

void Robot::halt(State s, const char* why) {
    left_.stop();
    right_.stop();
    motion_owner_ = -1;
    state_ = s;
    if (why != nullptr) reason_ = why;
}

Reply Robot::manual_drive(int client, double left, double right) {
    if (mode_ != Mode::Manual) return Reply::error("wrong mode: manual drive needs setMode manual");
    if (state_ == State::Testing) return Reply::error("busy: a wheel test is running (stop ends it)");
    if (left != 0.0 || right != 0.0)
        if (auto no = motion_refused(Motion::Manual)) return Reply::error(*no);
    left_.set_target(left);
    right_.set_target(right);
    const bool moving = left_.target() != 0.0 || right_.target() != 0.0;
    state_ = moving ? State::Driving : State::Idle;
    if (moving) reason_ = "none";
    motion_owner_ = moving ? client : -1;
    last_manual_us_ = clock_.now_us();
    return Reply::ok();
}

Reply Robot::path_command(const std::vector<std::string_view>& w) {
    if (w.size() < 2) return Reply::error("wrong number of arguments: path takes clear, add X Y or start");
    const std::string_view sub = w[1];
    if (sub == "clear") {
        if (w.size() != 2) return Reply::error("wrong number of arguments: path clear takes 0");
        if (mode_ == Mode::Auto) halt(State::Idle, nullptr);
        moves_.clear();
        follower_.clear();
        return Reply::ok();
    }
    if (sub == "add") return path_add(w);
    if (sub == "start") {
        if (w.size() != 2) return Reply::error("wrong number of arguments: path start takes 0");
        return path_start();
    }
    return Reply::error("out of range: path takes clear, add or start");
}

Reply Robot::path_add(const std::vector<std::string_view>& w) {
    if (w.size() != 4) return Reply::error("wrong number of arguments: path add takes 2");
    double xy[2];
    if (auto err = parse_numbers(w, 2, 2, xy)) return *err;
    if (std::fabs(xy[0]) > 1e5 || std::fabs(xy[1]) > 1e5)
        return Reply::error("out of range: path add takes |x|,|y| <= 100000 m");
    return queue_leg({LegKind::Waypoint, {xy[0], xy[1]}, 0.0});
}

Reply Robot::queue_leg(const Leg& leg) {
    if (moves_.size() >= cfg_.max_waypoints)
        return Reply::error("out of range: path holds at most " + std::to_string(cfg_.max_waypoints) +
                            " waypoints and moves");
    if (state_ == State::Driving && mode_ == Mode::Auto)
        return Reply::error("wrong mode: path add while driving; send path clear first");
    moves_.add(leg);
    if (state_ == State::Arrived) state_ = State::Idle;
    return Reply::ok();
}

Reply Robot::path_start() {
    if (mode_ != Mode::Auto) return Reply::error("wrong mode: path start needs setMode auto");
    if (moves_.size() == 0) return Reply::error("empty path: add waypoints first");
    if (auto no = motion_refused(Motion::Path)) return Reply::error(*no);
    moves_.start(follower_);
    state_ = State::Driving;
    reason_ = "none";
    return Reply::ok();
}

void Robot::set_mode(Mode m) {
    if (m == mode_) return;
    halt(State::Idle, state_ == State::Driving ? "mode" : nullptr);
    mode_ = m;
}

void Robot::drop_motion() {
    if (test_) {
        test_.reset();
        test_result_ = "aborted";
    }
    follower_.clear();
    moves_.clear();
}

void Robot::stop_all(const char* why) {
    const bool moving = state_ == State::Driving || state_ == State::Testing;
    drop_motion();
    halt(moving ? State::Stopped : state_, moving ? why : nullptr);
}

void Robot::watchdog_tripped(uint32_t gap_ms) {
    if (state_ != State::Driving) {
        stop_all();
        return;
    }
    drop_motion();
    halt(State::Fault, "watchdog");
    late_ms_ = gap_ms > cfg_.period_ms ? gap_ms - cfg_.period_ms : 0;
}

void Robot::collided() {
    ++collisions_;
    drop_motion();
    halt(State::Blocked, "collision");
}

void Robot::client_disconnected(int client) {
    seed_clients_.erase(client);
    if (mode_ == Mode::Manual && motion_owner_ == client) halt(State::Stopped, "disconnect");
    if (disconnect_hook_) disconnect_hook_(client);
}

bool Robot::moving() const {
    constexpr double kStill = 0.05;  // rad/s at the wheel: the encoders' noise, standing
    return state_ == State::Driving || state_ == State::Testing || left_.target() != 0.0 ||
           right_.target() != 0.0 || std::fabs(left_.speed()) > kStill || std::fabs(right_.speed()) > kStill;
}

void Robot::set_gyro(RateGyro* gyro) {
    if (gyro) gyro_.emplace(*gyro);
    else gyro_.reset();
}

void Robot::set_lidar(ByteSource* port) {
    if (port) lidar_.emplace(*port);
    else lidar_.reset();
}

Reply Robot::scan_command(const std::vector<std::string_view>& w) const {
    if (w.size() > 2) return Reply::error("wrong number of arguments: getScan takes [SEQ]");
    double seen = -1;
    if (w.size() == 2) {
        const auto v = parse_number(w[1]);
        if (!v) return Reply::error("bad number: " + std::string(w[1].substr(0, 32)));
        if (*v < 0 || *v > 4294967295.0 || *v != std::floor(*v))
            return Reply::error("out of range: getScan takes a whole turn number");
        seen = *v;
    }
    if (!lidar_) return Reply::error("no lidar");
    const uint64_t now = clock_.now_us();
    if (std::string_view(lidar_->state(now)) == "stalled")
        return Reply::error("lidar stalled: no turn for " + std::to_string(lidar_->silent_us(now) / 1000) +
                            " ms (is its motor turning?)");
    if (!lidar_->has_scan()) return Reply::error("no scan yet");
    if (seen >= lidar_->scan().seq) return {std::to_string(lidar_->scan().seq)};  // nothing newer
    served_turn_ = lidar_->scan().seq;
    return {scan_reply(lidar_->scan())};
}

Reply Robot::correct_command(const std::vector<std::string_view>& w) {
    double v[4];
    if (auto err = parse_numbers(w, 1, 4, v)) return *err;
    if (v[0] < 0 || v[0] > 1.8e19 || v[0] != std::floor(v[0]))
        return Reply::error("out of range: correctPose takes whole microseconds of robot time");
    if (std::fabs(v[1]) > 1e5 || std::fabs(v[2]) > 1e5 || std::fabs(v[3]) > 1e3)
        return Reply::error("out of range: correctPose takes |x|,|y| <= 100000 m and |theta| <= 1000 rad");
    if (!apply_fix(static_cast<uint64_t>(v[0]), {v[1], v[2], v[3]}, cfg_.correction_gain))
        return Reply::error("too old: correctPose time is not in the last " +
                            std::to_string((history_.newest_us() - history_.oldest_us()) / 1000) + " ms");
    return Reply::ok();
}

bool Robot::apply_fix(uint64_t t_us, const Pose& measured, double gain) {
    const auto raw_then = history_.at(t_us);
    if (!raw_then) return false;
    odom_.correct(*raw_then, measured, gain);
    ++corrections_;
    return true;
}

Reply Robot::battery_reply() const {
    if (!battery_.known()) return Reply::error("no battery reading");
    return {fmt(battery_.volts()) + " " + fmt(battery_.percent())};
}

LedPattern Robot::led_pattern() const {
    LedInputs in;
    in.booting = booting_;
    in.wifi = wifi_;
    in.clients = clients_;
    in.mode = mode_;
    in.state = state_;
    in.battery = battery_.level();
    return choose_pattern(in);
}

void Robot::set_battery_sensor(BatterySensor* s) {
    battery_sensor_ = s;
    if (s != nullptr) battery_.sample(s->volts());
}

// At the cutoff every motion stops, to protect the pack.
void Robot::check_battery() {
    if (battery_sensor_ == nullptr) return;
    battery_.sample(battery_sensor_->volts());
    if (battery_.level() == BatteryLevel::Cutoff && state_ == State::Driving) stop_all("battery_cutoff");
}

std::optional<std::string> Robot::start_test(std::unique_ptr<WheelTest> test) {
    if (mode_ != Mode::Manual) return std::string("wrong mode: wheel tests need setMode manual");
    if (state_ == State::Driving || state_ == State::Testing)
        return std::string("busy: stop the robot first");
    if (auto no = motion_refused(Motion::Manual)) return no;
    halt(State::Testing, "none");
    test_ = std::move(test);
    test_result_ = "running";
    return std::nullopt;
}

void Robot::run_test(double dt) {
    if (test_->step(left_, right_, dt)) return;
    test_result_ = test_->result();
    test_.reset();
    halt(State::Idle, "test_done");
}

// Each wheel over the period just measured; a fault stops everything and latches.
void Robot::check_faults(double dt) {
    if (test_ && !test_->closed_loop()) return;
    const WheelFault l = left_faults_.step(cfg_, left_.setpoint(), left_.speed(), left_.duty(), left_.ticks(), dt);
    const WheelFault r = right_faults_.step(cfg_, right_.setpoint(), right_.speed(), right_.duty(), right_.ticks(), dt);
    if (l == WheelFault::None && r == WheelFault::None) return;
    fault_ = l != WheelFault::None ? l : r;
    fault_reason_ = std::string(to_string(fault_)) + (l != WheelFault::None ? "_left" : "_right");
    const bool testing = test_ != nullptr;
    drop_motion();
    if (testing) test_result_ = "aborted: " + fault_reason_;
    halt(State::Fault, fault_reason_.c_str());
}

void Robot::control_step() {
    check_battery();
    const uint64_t now = clock_.now_us();
    double dt = static_cast<double>(now - last_step_us_) * 1e-6;
    last_step_us_ = now;
    if (dt <= 0) dt = cfg_.period_ms * 1e-3;
    const int64_t dl = left_.sense(dt), dr = right_.sense(dt);
    double dth;
    if (gyro_ && gyro_->dtheta(dt, dl == 0 && dr == 0, dth)) odom_.update(dl, dr, dth);
    else odom_.update(dl, dr);
    history_.push(now, odom_.raw());
    if (lidar_) lidar_->poll(now, history_, odom_.raw());
    check_faults(dt);
    double fx, fy, fth;
    if (fix_ && fix_->take(now, fx, fy, fth))  // a share of each fix: its noise averages out
        apply_fix(now, {fx, fy, fth}, cfg_.fix_gain);
    if (test_) {
        run_test(dt);
        return;
    }
    if (mode_ == Mode::Manual && state_ == State::Driving && cfg_.deadman_ms > 0 &&
        seed_clients_.count(motion_owner_) == 0 &&
        now - last_manual_us_ > static_cast<uint64_t>(cfg_.deadman_ms) * 1000)
        halt(State::Stopped, "deadman");
    if (mode_ == Mode::Auto && state_ == State::Driving) {
        follower_.set_still(left_.still() && right_.still());
        const Twist t = moves_.step(odom_.pose(), follower_, cfg_.follower_speed, cfg_.follower_turn_rate);
        if (moves_.finished()) {
            halt(State::Arrived, "arrived");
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
                    " wp=" + std::to_string(moves_.done()) +
                    " wps=" + std::to_string(moves_.size()) +
                    " deadman=" + std::to_string(cfg_.deadman_ms) +
                    " speed=" + fmt(manual_speed_) +
                    " left=" + fmt(left_.speed()) + " right=" + fmt(right_.speed()) +
                    " x=" + fmt(p.x) + " y=" + fmt(p.y) + " theta=" + fmt(p.theta) +
                    " clients=" + std::to_string(clients_) +
                    " auth=" + (auth_required_ ? "on" : "off") +
                    " battery=" + (battery_.known() ? fmt(battery_.volts()) : std::string("unknown")) +
                    " battery_level=" + to_string(battery_.level()) +
                    " collisions=" + std::to_string(collisions_) +
                    " reason=" + reason_ + " late_ms=" + std::to_string(late_ms_) +
                    " set_left=" + fmt(left_.setpoint()) + " set_right=" + fmt(right_.setpoint()) +
                    " fault=" + (fault_ == WheelFault::None ? std::string("none") : fault_reason_) +
                    " lidar=" + (lidar_ ? lidar_->state(clock_.now_us()) : "none") +
                    " scans=" + std::to_string(lidar_ ? lidar_->scans() : 0) +
                    " corrections=" + std::to_string(corrections_) +
                    " gyro=" + (gyro_ ? (gyro_->settled() ? "ok" : "settling") : "none");
    return s;
}

bool run_period(Robot& bot, MotorWatchdog& watchdog, uint64_t now_us, uint32_t frozen_ms) {
    const bool tripped = watchdog.step_ran(now_us);
    if (tripped) bot.watchdog_tripped(static_cast<uint32_t>(watchdog.late_us() / 1000));
    if (frozen_ms > 0) bot.watchdog_tripped(frozen_ms);  // the task watchdog's reset: motors already stopped
    bot.control_step();
    return tripped;
}

}  // namespace robot
