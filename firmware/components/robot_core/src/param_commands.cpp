#include "robot_core/param_commands.hpp"

#include <string>

#include "robot_core/robot.hpp"

namespace robot {


void ParamCommands::attach(ParamStorage* storage) {
    storage_ = storage;
    load_ = {};
    if (storage_ == nullptr) return;
    const auto blob = storage_->read();
    if (!blob) return;
    stored_ = *blob;
    RobotConfig cfg = robot_.defaults();
    load_ = decode_params(*blob, cfg);
    robot_.reconfigure(cfg);
}

Reply ParamCommands::list() const {
    std::string out;
    for (const auto& p : param_table()) out += (out.empty() ? "" : " ") + describe(p, robot_.config());
    return {out};
}

Reply ParamCommands::get(std::string_view name) const {
    const ParamInfo* p = find_param(name);
    if (p == nullptr) return Reply::error("unknown parameter: " + std::string(name.substr(0, 40)));
    return {fmt(p->get(robot_.config()))};
}

Reply ParamCommands::set(std::string_view name, std::string_view value, bool confirmed) {
    const ParamInfo* p = find_param(name);
    if (p == nullptr) return Reply::error("unknown parameter: " + std::string(name.substr(0, 40)));
    const auto v = parse_number(value);
    if (!v) return Reply::error("bad number: " + std::string(value.substr(0, 32)));
    if (auto bad = check_value(*p, *v)) return Reply::error(*bad);
    if (is_kinematic(*p) && robot_.moving())
        return Reply::error("busy: " + std::string(p->name) + " cannot change while the robot moves");
    if (!confirmed)
        if (auto far = check_physical(*p, *v, robot_.defaults())) return Reply::error(*far);
    RobotConfig cfg = robot_.config();
    const double old = p->get(cfg);
    p->set(cfg, *v);
    if (auto bad = check_config(cfg)) return Reply::error(*bad);
    robot_.reconfigure(cfg);
    if (p->get(cfg) != old)
        robot_.log(std::string("param ") + p->name + " " + fmt_short(old) + " -> " + fmt_short(p->get(cfg)) +
                   (confirmed ? " (confirmed)" : ""));
    return Reply::ok();
}

Reply ParamCommands::save() {
    if (storage_ == nullptr) return Reply::error("no parameter storage");
    const std::string blob = encode_params(robot_.config());
    if (blob == stored_) return Reply::ok();  // what is stored already: the flash is spared
    const uint64_t now = robot_.now_us();
    if (saved_once_ && now - saved_at_us_ < kSaveGapUs)
        return Reply::error("busy: the parameters were saved less than 1 s ago");
    if (!storage_->write(blob)) return Reply::error("save failed");
    stored_ = blob;
    saved_at_us_ = now, saved_once_ = true;
    load_ = {true, kParamSchema, {}, {}};
    robot_.log("params saved");
    return Reply::ok();
}

Reply ParamCommands::reset() {
    robot_.reconfigure(robot_.defaults());
    if (storage_ != nullptr && !storage_->erase()) return Reply::error("erase failed: defaults in use until restart");
    load_ = {};
    stored_.clear();
    robot_.log("params reset to the built-in set");
    return Reply::ok();
}

// schema=N stored=S reset=NAME(why),... : what this firmware uses and what it read at boot.
Reply ParamCommands::info() const {
    std::string reset;
    for (const auto& r : load_.reset) {
        std::string item = r;
        for (char& ch : item) if (ch == ' ') ch = '_';
        reset += (reset.empty() ? "" : ",") + item;
    }
    return {"schema=" + std::to_string(kParamSchema) + " stored=" + std::to_string(load_.schema) +
            " storage=" + (storage_ ? "yes" : "no") + " reset=" + (reset.empty() ? "none" : reset) +
            (load_.error.empty() ? "" : " error=unreadable")};
}

}  // namespace robot
