// The robot's commands, one row each: name, arguments, help word, handler (commands.hpp).
// The rows run inside Robot (a static member), so a handler reaches what it needs directly.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "robot_core/commands.hpp"
#include "robot_core/robot.hpp"
#include "robot_core/version.hpp"

namespace robot {

const std::vector<Command>& Robot::commands() {
    using R = Robot;
    // the thesis drove manual commands at 0.8 of its wheel speed setting
    static const auto manual = [](R& r, int client, double l, double rr) {
        const double m = r.manual_speed_ * r.cfg_.manual_share;
        return r.manual_drive(client, l * m, rr * m);
    };
    static const std::vector<Command> table = {
        {"ping", 0, "ping", [](R&, int, const Words&) { return Reply{"pong"}; }},
        // motor-shaft rad/s in the thesis's order: its "left" motor first, the one on GPIO
        // 22/21, which is the right-hand wheel (firmware/README.md, Wiring)
        {"getRadialEngineSpeed", 0, "getRadialEngineSpeed", [](R& r, int, const Words&) {
             return Reply{fmt(r.right_.motor_speed()) + " " + fmt(r.left_.motor_speed())};
         }},
        {"getWheelSpeed", 0, "getWheelSpeed", [](R& r, int, const Words&) {
             return Reply{fmt(r.left_.speed()) + " " + fmt(r.right_.speed())};
         }},
        {"setMode", 1, "setMode(manual|auto)", [](R& r, int, const Words& w) {
             if (w[1] != "manual" && w[1] != "auto") return Reply::error("out of range: setMode takes manual or auto");
             r.set_mode(w[1] == "manual" ? Mode::Manual : Mode::Auto);
             return Reply::ok();
         }},
        {"setWheelRadialSpeed", 1, "setWheelRadialSpeed(F)", [](R& r, int, const Words& w) {
             double v[1];
             if (auto err = parse_numbers(w, 1, 1, v)) return *err;
             if (v[0] < 0) return Reply::error("out of range: setWheelRadialSpeed takes a speed >= 0");
             r.manual_speed_ = std::min(v[0], r.cfg_.max_wheel_speed);
             return Reply::ok();
         }},
        {"forward", 0, "forward", [](R& r, int c, const Words&) { return manual(r, c, 1, 1); }},
        {"backwards", 0, "backwards", [](R& r, int c, const Words&) { return manual(r, c, -1, -1); }},
        // turnLeft: right wheel forward, left back (heading turns towards -y)
        {"turnLeft", 0, "turnLeft", [](R& r, int c, const Words&) { return manual(r, c, -1, 1); }},
        {"turnRight", 0, "turnRight", [](R& r, int c, const Words&) { return manual(r, c, 1, -1); }},
        {"noMovment", 0, "noMovment", [](R& r, int c, const Words&) { return manual(r, c, 0, 0); }},
        {"stop", 0, "stop", [](R& r, int, const Words&) {
             r.stop_all("stop");
             return Reply::ok();
         }},
        {"setSpeed", 2, "setSpeed(L,R)", [](R& r, int c, const Words& w) {
             double v[2];
             if (auto err = parse_numbers(w, 1, 2, v)) return *err;
             return r.manual_drive(c, v[0], v[1]);
         }},
        {"setPose", 3, "setPose(X,Y,THETA)", [](R& r, int, const Words& w) {
             double v[3];
             if (auto err = parse_numbers(w, 1, 3, v)) return *err;
             if (std::fabs(v[0]) > 1e5 || std::fabs(v[1]) > 1e5 || std::fabs(v[2]) > 1e3)
                 return Reply::error("out of range: setPose takes |x|,|y| <= 100000 m and |theta| <= 1000 rad");
             r.odom_.set_pose({v[0], v[1], v[2]});
             if (r.pose_hook_) r.pose_hook_(r.odom_.pose());
             return Reply::ok();
         }},
        {"getPose", 0, "getPose", [](R& r, int, const Words&) {
             const Pose& p = r.odom_.pose();
             return Reply{fmt(p.x) + " " + fmt(p.y) + " " + fmt(p.theta)};
         }},
        {"path", kAnyArgs, "path(clear|add X Y|start)", [](R& r, int, const Words& w) { return r.path_command(w); }},
        {"start", 0, "start", [](R& r, int, const Words&) { return r.path_start(); }},
        {"addForwardPath", 1, "addForwardPath(CM)", [](R& r, int, const Words& w) {
             return r.relative_move(w, LegKind::Straight, 1.0);
         }},
        {"addBackwardPath", 1, "addBackwardPath(CM)", [](R& r, int, const Words& w) {
             return r.relative_move(w, LegKind::Straight, -1.0);
         }},
        {"addTurnLeftPath", 1, "addTurnLeftPath(DEG)", [](R& r, int, const Words& w) {
             return r.relative_move(w, LegKind::Turn, 1.0);
         }},
        {"addTurnRightPath", 1, "addTurnRightPath(DEG)", [](R& r, int, const Words& w) {
             return r.relative_move(w, LegKind::Turn, -1.0);
         }},
        {"getStatus", 0, "getStatus", [](R& r, int, const Words&) { return Reply{r.status()}; }},
        {"setDeadman", 1, "setDeadman(MS)", [](R& r, int, const Words& w) {
             double v[1];
             if (auto err = parse_numbers(w, 1, 1, v)) return *err;
             if (v[0] < 0 || v[0] > 60000 || v[0] != std::floor(v[0]))
                 return Reply::error("out of range: setDeadman takes whole milliseconds 0..60000");
             r.cfg_.deadman_ms = static_cast<uint32_t>(v[0]);
             return Reply::ok();
         }},
        {"getBattery", 0, "getBattery", [](R& r, int, const Words&) { return r.battery_reply(); }},
        {"getLeds", 0, "getLeds", [](R& r, int, const Words&) { return Reply{describe(r.leds(), r.led_pattern())}; }},
        {"getVersion", 0, "getVersion", [](R&, int, const Words&) {
             return Reply{std::string("pathbot ") + kFirmwareVersion + " " + kProtocolVersion};
         }},
        {"hello", 0, "hello", nullptr},
        {"auth", 2, "auth(CNONCE TAG)", nullptr},
        {"help", 0, "help", [](R& r, int, const Words&) {
             return Reply{help_text() + (r.lidar_ ? "" : " (no lidar: getScan answers error no lidar)")};
         }},
        {"close", 0, "close", [](R&, int, const Words&) { return Reply{"ok", true}; }},
        {"params", 0, "params", [](R& r, int, const Words&) { return r.params_.list(); }},
        {"getParam", 1, "getParam(NAME)", [](R& r, int, const Words& w) { return r.params_.get(w[1]); }},
        {"setParam", 2, "setParam(NAME,VALUE)", [](R& r, int, const Words& w) { return r.params_.set(w[1], w[2]); }},
        {"confirmParam", 2, "confirmParam(NAME,VALUE)",
         [](R& r, int, const Words& w) { return r.params_.set(w[1], w[2], true); }},
        {"saveParams", 0, "saveParams", [](R& r, int, const Words&) { return r.params_.save(); }},
        {"resetParams", 0, "resetParams", [](R& r, int, const Words&) { return r.params_.reset(); }},
        {"paramsInfo", 0, "paramsInfo", [](R& r, int, const Words&) { return r.params_.info(); }},
        {"stepTest", 3, "stepTest(L|R,SPEED,MS)", [](R& r, int, const Words& w) { return r.tests_.step_test(w); }},
        {"selfTest", 0, "selfTest", [](R& r, int, const Words&) { return r.tests_.self_test(); }},
        {"testResult", 0, "testResult", [](R& r, int, const Words&) { return Reply{r.test_result_}; }},
        {"clearFault", 0, "clearFault", [](R& r, int, const Words&) {
             if (r.fault_ == WheelFault::None) return Reply::error("no fault");
             r.fault_ = WheelFault::None;
             r.left_faults_.reset();
             r.right_faults_.reset();
             if (r.state_ == State::Fault) r.state_ = State::Idle;
             return Reply::ok();
         }},
        {"getTelemetry", 0, "getTelemetry", [](R& r, int, const Words&) { return Reply{r.telemetry()}; }},
        {"getScan", kAnyArgs, "getScan([SEQ])", [](R& r, int, const Words& w) { return r.scan_command(w); }},
        {"correctPose", 4, "correctPose(T_US,X,Y,THETA)", [](R& r, int, const Words& w) { return r.correct_command(w); }},
    };
    return table;
}

}  // namespace robot
