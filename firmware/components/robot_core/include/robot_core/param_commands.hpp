// The parameter commands: params, getParam NAME, setParam NAME VALUE, saveParams,
// resetParams, paramsInfo (docs/PROTOCOL.md, *Parameters*). Values take effect at once;
// saveParams keeps them over a restart, resetParams goes back to the built-in defaults.
#pragma once

#include <string_view>
#include <vector>

#include "robot_core/param_store.hpp"
#include "robot_core/protocol.hpp"

namespace robot {

class Robot;

class ParamCommands {
public:
    explicit ParamCommands(Robot& robot) : robot_(robot) {}
    // Reads what storage holds into the robot (at boot); the report stays for paramsInfo.
    void attach(ParamStorage* storage);
    const ParamLoad& load() const { return load_; }
    // The commands' answers (the robot's command table counted their arguments).
    Reply list() const;
    Reply get(std::string_view name) const;
    // setParam, and with `confirmed` confirmParam: a kinematic value far from the hardware's.
    Reply set(std::string_view name, std::string_view value, bool confirmed = false);
    // Written only when the set differs from the one stored, and at most once a second
    // (the ESP32's flash wears out): sooner is `error busy`.
    Reply save();
    static constexpr uint64_t kSaveGapUs = 1'000'000;
    Reply reset();
    Reply info() const;

private:
    Robot& robot_;
    ParamStorage* storage_ = nullptr;
    ParamLoad load_;
    std::string stored_;          // the blob last read or written: saving it again writes nothing
    uint64_t saved_at_us_ = 0;
    bool saved_once_ = false;
};

}  // namespace robot
