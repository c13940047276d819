// The robot: modes, commands, the control step, deadman and the waypoint follower.
// It starts no threads; the platform calls handle() for each request line and
// control_step() every period, from one thread (or under one lock).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "robot_core/battery.hpp"
#include "robot_core/commands.hpp"
#include "robot_core/config.hpp"
#include "robot_core/fault_detector.hpp"
#include "robot_core/follower.hpp"
#include "robot_core/gyro.hpp"
#include "robot_core/hal.hpp"
#include "robot_core/kinematics.hpp"
#include "robot_core/lidar.hpp"
#include "robot_core/line_framer.hpp"
#include "robot_core/moves.hpp"
#include "robot_core/odometry.hpp"
#include "robot_core/param_commands.hpp"
#include "robot_core/pose_history.hpp"
#include "robot_core/protocol.hpp"
#include "robot_core/status_leds.hpp"
#include "robot_core/test_commands.hpp"
#include "robot_core/wheel.hpp"
#include "robot_core/watchdog.hpp"
#include "robot_core/wheel_test.hpp"

namespace robot {

enum class Mode { Manual, Auto };
enum class State { Idle, Driving, Arrived, Stopped, Fault, Blocked, Testing };

const char* to_string(Mode m);
const char* to_string(State s);

class Robot {
public:
    // Extra commands of a platform (robot-sim's simTruePose): return true if handled.
    using Extension = std::function<bool(int client, const std::vector<std::string_view>& words, Reply& reply)>;
    using PoseHook = std::function<void(const Pose&)>;
    using ClientHook = std::function<void(int client)>;
    using LogHook = std::function<void(std::string_view line)>;

    Robot(const RobotConfig& cfg, MotorOutput& left, MotorOutput& right,
          Encoder& left_enc, Encoder& right_enc, Clock& clock);

    Reply handle(int client, std::string_view line);
    static Reply frame_error(FrameError e);
    void control_step();
    void client_disconnected(int client);
    // A connection served in the thesis's seed framing: its manual commands drive until
    // noMovment or stop, as the thesis firmware did (no deadman; a disconnect still stops).
    void set_seed_client(int client) { seed_clients_.insert(client); }
    // Every motion stops, the path is dropped; a robot that was moving is stopped, because why.
    void stop_all(const char* why = nullptr);
    // The command table (command_table.cpp; commands.hpp reads it).
    static const std::vector<Command>& commands();
    // The motors were stopped behind the core's back; gap_ms: the time since the step before.
    void watchdog_tripped(uint32_t gap_ms = 0);
    void collided();                 // robot-sim: the disc touched a wall; motion stops
    void set_extension(Extension e) { extension_ = std::move(e); }
    void set_pose_hook(PoseHook h) { pose_hook_ = std::move(h); }
    void set_disconnect_hook(ClientHook h) { disconnect_hook_ = std::move(h); }  // after the core's own
    // Where the robot tells what it changed (a parameter set): ESP_LOGI, robot-sim's stderr.
    void set_log(LogHook h) { log_ = std::move(h); }
    void log(std::string_view line) const { if (log_) log_(line); }
    uint64_t now_us() const { return clock_.now_us(); }
    // The wheels are driven or still turning: a kinematic parameter may not change now.
    bool moving() const;
    void set_clients(int n) { clients_ = n; }
    void set_auth_required(bool on) { auth_required_ = on; }  // shown as auth=on|off
    void set_battery_sensor(BatterySensor* s);  // read now and at every step
    void set_position_fix(PositionFix* f) { fix_ = f; }  // the odometry follows its fixes
    // The lidar's UART (lidar.hpp): read every control step; getScan serves its turns.
    void set_lidar(ByteSource* port);
    const Lidar* lidar() const { return lidar_ ? &*lidar_ : nullptr; }
    // The newest turn getScan has served, by its number (any thread: robot-sim's --scan-pace).
    uint32_t served_turn() const { return served_turn_.load(); }
    // A rate gyro (gyro.hpp): the heading follows it between scans instead of the wheels.
    void set_gyro(RateGyro* gyro);
    const GyroHeading* gyro() const { return gyro_ ? &*gyro_ : nullptr; }
    const PoseHistory& history() const { return history_; }
    // A pose measured at robot time t_us (the laptop's localizer, a fix): applied where the
    // robot was then, with gain of the difference; false if t_us is not in the history.
    bool apply_fix(uint64_t t_us, const Pose& measured, double gain);
    void set_network(bool booting, bool wifi) { booting_ = booting, wifi_ = wifi; }  // for the LEDs
    LedPattern led_pattern() const;
    LedFrame leds() const { return render(led_pattern(), clock_.now_us() / 1000); }
    const Battery& battery() const { return battery_; }
    // Runtime parameters (params.hpp): the set in use, the built-in one, and a new set to use
    // now (already checked: check_value, check_config). The storage is read at once.
    const RobotConfig& config() const { return cfg_; }
    const RobotConfig& defaults() const { return defaults_; }
    void reconfigure(const RobotConfig& cfg);
    void set_param_storage(ParamStorage* s) { params_.attach(s); }
    const ParamLoad& param_load() const { return params_.load(); }
    // A wheel test (stepTest, selfTest) takes the wheels until it is over: the reason it
    // cannot start now, or nothing. testResult: "running", its result, or "none".
    std::optional<std::string> start_test(std::unique_ptr<WheelTest> test);
    const std::string& test_result() const { return test_result_; }
    // A wheel fault latches: motion is refused until clearFault (fault_detector.hpp).
    WheelFault fault() const { return fault_; }

    Mode mode() const { return mode_; }
    State state() const { return state_; }
    // Why the last motion ended (getStatus reason=): none, arrived, stop, deadman, watchdog,
    // collision, battery_cutoff, disconnect, mode, test_done, and a wheel fault such as
    // encoder_dead_left (fault_detector.hpp).
    const char* reason() const { return reason_; }
    const Pose& pose() const { return odom_.pose(); }
    const std::vector<Waypoint>& path() const { return follower_.path(); }  // the group driven now
    const Wheel& left() const { return left_; }
    const Wheel& right() const { return right_; }
    uint32_t deadman_ms() const { return cfg_.deadman_ms; }
    std::string status() const;
    // getTelemetry: the compact line to plot from (telemetry.cpp, docs/PROTOCOL.md).
    std::string telemetry() const;

private:
    // The command c (find_command(w[0]), its arguments counted), or the platform's extension.
    Reply dispatch(int client, const std::vector<std::string_view>& w, const Command* c);
    // A connection in the thesis's seed framing gets the thesis's leniency (seed_dialect.cpp).
    Reply seed_handle(int client, std::vector<std::string_view> w);
    Reply manual_drive(int client, double left, double right);
    Reply path_command(const std::vector<std::string_view>& w);
    Reply path_add(const std::vector<std::string_view>& w);
    Reply path_start();
    Reply battery_reply() const;
    Reply scan_command(const std::vector<std::string_view>& w) const;
    Reply correct_command(const std::vector<std::string_view>& w);
    void check_battery();
    // addForwardPath and the like (move_commands.cpp): a straight leg or a turn, sign +1 or -1
    Reply relative_move(const std::vector<std::string_view>& w, LegKind kind, double sign);
    Reply queue_leg(const Leg& leg);
    void set_mode(Mode m);
    enum class Motion { Manual, Path };
    // Why a motion may not start now: a latched fault, the battery (a path needs more charge).
    std::optional<std::string> motion_refused(Motion kind) const;
    // The one way motion ends: wheels stopped, nobody owns them, state s because why
    // (nullptr keeps the reason).
    void halt(State s, const char* why);
    void drop_motion();  // a wheel test aborted, the path and the follower's legs dropped
    void check_faults(double dt);
    void run_test(double dt);

    const RobotConfig defaults_;
    RobotConfig cfg_;                // the wheels and the battery read it live
    Clock& clock_;
    Wheel left_, right_;
    Odometry odom_;
    DiffDrive drive_;
    Follower follower_;
    MoveQueue moves_;
    Mode mode_ = Mode::Manual;
    State state_ = State::Idle;
    double manual_speed_;
    ParamCommands params_{*this};
    TestCommands tests_{*this};
    std::unique_ptr<WheelTest> test_;
    std::string test_result_ = "none";
    FaultDetector left_faults_, right_faults_;
    WheelFault fault_ = WheelFault::None;
    std::string fault_reason_;       // reason_ points into it while a fault is latched
    uint64_t last_manual_us_ = 0;
    int motion_owner_ = -1;          // client whose manual command is moving the robot
    std::set<int> seed_clients_;     // connections in seed framing: exempt from the deadman
    uint64_t last_step_us_;
    int clients_ = 0;
    bool auth_required_ = false;
    uint32_t collisions_ = 0;
    const char* reason_ = "none";
    uint32_t late_ms_ = 0;           // with reason watchdog: how late the control step was
    Battery battery_;
    BatterySensor* battery_sensor_ = nullptr;
    PositionFix* fix_ = nullptr;
    PoseHistory history_;            // the raw odometry of the last control steps
    std::optional<Lidar> lidar_;
    std::optional<GyroHeading> gyro_;
    uint32_t corrections_ = 0;
    mutable std::atomic<uint32_t> served_turn_{0};
    bool booting_ = false, wifi_ = true;
    Extension extension_;
    PoseHook pose_hook_;
    ClientHook disconnect_hook_;
    LogHook log_;
};

// One control period as every platform runs it (app_main's timer, robot-sim's lock-step):
// the motor watchdog learns that the step runs, a trip since the step before (or a freeze of
// the whole chip the platform saw, frozen_ms) faults a moving robot, then the robot steps.
// True if the watchdog had tripped.
bool run_period(Robot& bot, MotorWatchdog& watchdog, uint64_t now_us, uint32_t frozen_ms = 0);

}  // namespace robot
