// The robot's parameters in NVS: one blob under namespace "pathbot", key "params". NVS
// commits a key atomically, so a reset during saveParams leaves the old set or the new one.
#pragma once

#include "robot_core/param_store.hpp"

namespace robot_esp {

class NvsParamStorage : public robot::ParamStorage {
public:
    std::optional<std::string> read() override;
    bool write(const std::string& blob) override;
    bool erase() override;
};

}  // namespace robot_esp
