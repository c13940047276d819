#include "robot_core/admission.hpp"

namespace robot {

Admission::Decision Admission::admit(const std::vector<Connection>& conns, uint64_t now_ms) const {
    if (!keyed_) {
        if (static_cast<int>(conns.size()) < max_clients_) return {Verdict::Admit, {}};
        if (auto idle = idle_one(conns, now_ms)) return {Verdict::Admit, idle, "error evicted: idle"};
        return {Verdict::Busy, {}};
    }
    int strangers = 0, slots = 0;
    for (const auto& c : conns) {
        if (c.probation) continue;
        ++slots;
        strangers += c.authenticated ? 0 : 1;
    }
    if (slots < max_clients_ && strangers < stranger_slots(max_clients_)) return {Verdict::Admit, {}};
    if (auto s = stranger(conns, now_ms, false)) return {Verdict::Admit, s, "error evicted: not authenticated"};
    int waiting = 0;
    for (const auto& c : conns) waiting += c.probation && !c.authenticated ? 1 : 0;
    if (waiting >= kMaxProbation) return {Verdict::Probation, oldest_waiting(conns), "error busy"};
    return {Verdict::Probation, {}};
}

Admission::Decision Admission::promote(int id, const std::vector<Connection>& conns, uint64_t now_ms) const {
    int authenticated = 0, used = 0;
    for (const auto& c : conns) {
        if (c.id == id || c.probation) continue;
        ++used;
        authenticated += c.authenticated ? 1 : 0;
    }
    if (authenticated >= max_clients_) return {Verdict::Busy, {}};
    if (used < max_clients_) return {Verdict::Admit, {}};
    // a client with the key outranks a stranger, even one in its grace period
    return {Verdict::Admit, stranger(conns, now_ms, true), "error evicted: not authenticated"};
}

uint64_t Admission::next_failure_answer(uint64_t now_ms) {
    if (answered_ && now_ms > last_failure_answer_ms_ + 60000) failures_in_a_row_ = 0;  // quiet: forgiven
    const int doublings = std::clamp(failures_in_a_row_ - 1, 0, 4);
    const uint64_t step = std::min(kMaxAuthDelayMs, kAuthFailDelayMs << doublings);
    last_failure_answer_ms_ = answered_ ? std::max(now_ms + kAuthFailDelayMs, last_failure_answer_ms_ + step)
                                        : now_ms + kAuthFailDelayMs;
    answered_ = true;
    ++failures_in_a_row_;
    return last_failure_answer_ms_;
}

// The client silent longest, if silent for idle_evict_ms; clients that keep talking stay.
std::optional<int> Admission::idle_one(const std::vector<Connection>& conns, uint64_t now_ms) const {
    const Connection* oldest = nullptr;
    for (const auto& c : conns)
        if (!oldest || c.last_request_ms < oldest->last_request_ms) oldest = &c;
    if (!oldest || now_ms - oldest->last_request_ms < idle_evict_ms_) return std::nullopt;
    return oldest->id;
}

// A connection that has failed to authenticate (a guesser), else the oldest one that has not
// authenticated in its first kStrangerGraceMs; never an authenticated client.
std::optional<int> Admission::stranger(const std::vector<Connection>& conns, uint64_t now_ms, bool any) const {
    const Connection* pick = nullptr;
    for (const auto& c : conns) {
        if (c.authenticated || c.probation) continue;
        const bool failed = c.failures > 0;
        if (!any && !failed && now_ms - c.opened_ms < kStrangerGraceMs) continue;
        const bool pick_failed = pick && pick->failures > 0;
        if (!pick || (failed && !pick_failed) || (failed == pick_failed && c.opened_ms < pick->opened_ms)) pick = &c;
    }
    return pick ? std::optional<int>(pick->id) : std::nullopt;
}

std::optional<int> Admission::oldest_waiting(const std::vector<Connection>& conns) const {
    const Connection* oldest = nullptr;
    for (const auto& c : conns)
        if (c.probation && !c.authenticated && (!oldest || c.opened_ms < oldest->opened_ms)) oldest = &c;
    return oldest ? std::optional<int>(oldest->id) : std::nullopt;
}

}  // namespace robot
