#include "robot_core/param_store.hpp"

#include <set>

#include "robot_core/protocol.hpp"

namespace robot {

namespace {

constexpr std::string_view kMagic = "pathbot-params";

const ParamInfo* lookup(const std::vector<ParamInfo>& table, std::string_view name) {
    for (const auto& p : table)
        if (name == p.name) return &p;
    return nullptr;
}

// The next line of text (without its newline); advances pos.
std::string_view next_line(std::string_view text, std::size_t& pos) {
    const std::size_t end = text.find('\n', pos);
    const std::string_view line = text.substr(pos, end == std::string_view::npos ? text.npos : end - pos);
    pos = end == std::string_view::npos ? text.size() : end + 1;
    return line;
}

}  // namespace

std::string encode_params(const RobotConfig& cfg, int schema, const std::vector<ParamInfo>& table) {
    std::string out = std::string(kMagic) + " " + std::to_string(schema) + "\n";
    for (const auto& p : table) out += std::string(p.name) + " " + fmt_exact(p.get(cfg)) + "\n";
    return out;
}

ParamLoad decode_params(std::string_view blob, RobotConfig& cfg, int schema,
                        const std::vector<ParamInfo>& table) {
    ParamLoad load;
    if (blob.size() > kMaxParamBlob) {
        load.error = "stored parameters too long";
        return load;
    }
    std::size_t pos = 0;
    const auto head = split_words(next_line(blob, pos));
    const auto version = head.size() == 2 && head[0] == kMagic ? parse_number(head[1]) : std::nullopt;
    if (!version || *version < 1 || *version > 1e6 || *version != static_cast<int>(*version)) {
        load.error = "stored parameters unreadable";
        return load;
    }
    load.stored = true;
    load.schema = static_cast<int>(*version);
    RobotConfig next = cfg;
    std::set<std::string_view> seen;
    while (pos < blob.size()) {
        const auto w = split_words(next_line(blob, pos));
        if (w.empty()) continue;
        const ParamInfo* p = lookup(table, w[0]);
        if (p == nullptr) {
            load.reset.push_back(std::string(w[0].substr(0, 40)) + " (unknown)");
            continue;
        }
        if (!seen.insert(p->name).second) continue;
        const auto v = w.size() == 2 ? parse_number(w[1]) : std::nullopt;
        if (p->since > load.schema) load.reset.push_back(std::string(p->name) + " (changed)");
        else if (!v || check_value(*p, *v)) load.reset.push_back(std::string(p->name) + " (out of range)");
        else p->set(next, *v);
    }
    for (const auto& p : table)
        if (!seen.count(p.name))
            load.reset.push_back(std::string(p.name) + (load.schema < schema ? " (new)" : " (missing)"));
    if (auto bad = check_config(next)) {  // a set that does not hang together: all defaults
        load.reset = {"all (" + *bad + ")"};
        return load;
    }
    cfg = next;
    return load;
}

}  // namespace robot
