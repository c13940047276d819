// Parameters in non-volatile memory: the text blob saveParams writes (NVS on the ESP32, a
// file in robot-sim's --state-dir) and how a stored set is read back into the defaults,
// across schema versions: what still fits is kept, what does not is reset and reported.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "robot_core/config.hpp"
#include "robot_core/params.hpp"

namespace robot {

// Where the platform keeps the blob. All three are whole-blob operations: a write either
// replaces the stored blob or leaves the old one (NVS commits a key atomically; robot-sim
// renames a synced temporary file over the old one).
class ParamStorage {
public:
    virtual ~ParamStorage() = default;
    virtual std::optional<std::string> read() = 0;  // nothing when nothing is stored
    virtual bool write(const std::string& blob) = 0;
    virtual bool erase() = 0;
};

constexpr std::size_t kMaxParamBlob = 4096;

// "pathbot-params SCHEMA\n" and one "NAME VALUE\n" a parameter.
std::string encode_params(const RobotConfig& cfg, int schema = kParamSchema,
                          const std::vector<ParamInfo>& table = param_table());

struct ParamLoad {
    bool stored = false;             // a blob was found and read
    int schema = 0;                  // the blob's schema (0: none or unreadable)
    std::vector<std::string> reset;  // names left at (or put back to) their defaults, and why
    std::string error;               // the blob as a whole was unreadable
};

// Reads blob into cfg (which holds the defaults): each known parameter whose stored value
// fits its range, and whose meaning is no newer than the blob's schema, is taken.
ParamLoad decode_params(std::string_view blob, RobotConfig& cfg, int schema = kParamSchema,
                        const std::vector<ParamInfo>& table = param_table());

}  // namespace robot
