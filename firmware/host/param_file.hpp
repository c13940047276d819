// robot-sim's stand-in for NVS: the parameter blob in DIR/params.txt, replaced atomically
// (a synced temporary file of a fresh name renamed over the old one), so a kill at any
// instant leaves either the old set or the new one. It is read as every input is: a FIFO
// or a device there is refused, never waited on.
#pragma once

#include <string>

#include "robot_core/param_store.hpp"

namespace sim {

class FileParamStorage : public robot::ParamStorage {
public:
    explicit FileParamStorage(std::string dir);
    std::optional<std::string> read() override;
    bool write(const std::string& blob) override;
    bool erase() override;
    const std::string& path() const { return path_; }

private:
    std::string dir_, path_;
};

}  // namespace sim
