// Who may connect, and who makes room: the server's admission policy, portable (the server
// feeds it its connections and applies what it decides; tests drive it on a fake clock).
// Without a key: up to max_clients, then the one silent longest (idle_evict_ms) makes room.
// With a key: strangers (not yet authenticated) hold at most half the slots; past that a
// newcomer takes a guesser's or an old stranger's slot, never an authenticated client's, or
// waits on probation (a handshake lane without a slot). Failed authentications are answered
// one at a time, paced (next_failure_answer).
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

namespace robot {

// One connection as the policy sees it; times are milliseconds on one monotonic clock.
struct Connection {
    int id;
    bool authenticated = false;
    bool probation = false;
    int failures = 0;          // failed authentications on this connection
    uint64_t opened_ms = 0;
    uint64_t last_request_ms = 0;
};

class Admission {
public:
    static constexpr uint64_t kStrangerGraceMs = 2000;  // time enough for a client with the key
    static constexpr int kMaxProbation = 8;
    static constexpr uint64_t kAuthFailDelayMs = 1000, kMaxAuthDelayMs = 16000;
    static int stranger_slots(int max_clients) { return std::max(1, max_clients / 2); }

    Admission(int max_clients, bool keyed, uint32_t idle_evict_ms)
        : max_clients_(max_clients), keyed_(keyed), idle_evict_ms_(idle_evict_ms) {}

    enum class Verdict { Admit, Probation, Busy };
    struct Decision {
        Verdict verdict;
        std::optional<int> evict;  // close this one first (it makes room)
        const char* why = "";      // its last line: "error evicted: idle" ...
    };
    // A newcomer at now_ms, beside the connections there are.
    Decision admit(const std::vector<Connection>& conns, uint64_t now_ms) const;
    // A connection on probation authenticated: whether it gets a slot, and who makes room.
    Decision promote(int id, const std::vector<Connection>& conns, uint64_t now_ms) const;
    // When a failed authentication may be answered (1 s, 1 s, 2 s, 4 s, 8 s, then 16 s apart,
    // across all connections; a quiet minute forgives), counting it.
    uint64_t next_failure_answer(uint64_t now_ms);
    void auth_succeeded() { failures_in_a_row_ = 0; }
    int failures_in_a_row() const { return failures_in_a_row_; }

private:
    std::optional<int> idle_one(const std::vector<Connection>& conns, uint64_t now_ms) const;
    // any: also a stranger still in its grace period
    std::optional<int> stranger(const std::vector<Connection>& conns, uint64_t now_ms, bool any) const;
    std::optional<int> oldest_waiting(const std::vector<Connection>& conns) const;

    int max_clients_;
    bool keyed_;
    uint32_t idle_evict_ms_;
    uint64_t last_failure_answer_ms_ = 0;
    bool answered_ = false;
    int failures_in_a_row_ = 0;
};

}  // namespace robot
