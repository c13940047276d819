// The Asio TCP server: framing per client (newline or the thesis's seed framing), one reply
// per request, bounded write queues, TCP keepalive, idle eviction when full, and accept()
// that backs off on errors. Shared by the ESP32 target and robot-sim; every handler runs on
// the io_context's thread.
#pragma once

#include <asio.hpp>

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>

#include "robot_core/admission.hpp"
#include "robot_core/auth.hpp"
#include "robot_core/config.hpp"
#include "robot_core/robot.hpp"
#include "robot_core/seed_framer.hpp"

namespace robot_net {

class Server;
using Clock = std::chrono::steady_clock;

// Who may command the robot (docs/SECURITY.md). An empty key leaves the link open.
struct AuthSettings {
    std::string key;
    bool seed_allowed = false;          // seed framing while a key is set
    robot::AuthCrypto* crypto = nullptr; // required when key is set
};

class Session : public std::enable_shared_from_this<Session> {
public:
    Session(asio::ip::tcp::socket socket, Server& server, int id);
    void start();
    void close();
    // Send a last reply, then close (eviction, a broken session). Seal::No sends it as it is
    // even in a sealed session: the proof's refusal, a broken seal.
    enum class Seal { Yes, No };
    void close_with(const std::string& text, Seal seal = Seal::Yes);
    int id() const { return id_; }
    Clock::time_point last_request() const { return last_rx_; }
    Clock::time_point opened() const { return opened_; }
    bool authenticated() const { return gate_.authenticated(); }
    int failures() const { return gate_.failures(); }
    // On probation: admitted past the strangers' share of the slots, this connection may only
    // authenticate (hello, auth, close) within Server::kProbation, then it gets a slot.
    bool on_probation() const { return probation_; }
    void set_probation() { probation_ = true; }
    void clear_probation() { probation_ = false; }
    std::string peer() const;

private:
    void read();
    void on_bytes(std::size_t n);
    void handle(std::string_view line, robot::FrameError err);
    void serve(std::string_view line, robot::FrameError err);
    void delay_failure(const robot::AuthGate::Result& result);
    void resume_reading();
    void arm_pause();
    void authenticated(const std::string& ok_proof);
    void broken(const std::string& text);
    void send(const std::string& text);      // sealed once the session is
    void send_raw(const std::string& text);
    void flush();
    void write_some();
    void watch_progress();
    std::size_t backlog() const { return pending_.size() + inflight_.size() - written_; }

    asio::ip::tcp::socket socket_;
    Server& server_;
    int id_;
    robot::ConnectionFramer framer_;
    robot::AuthGate gate_;
    asio::steady_timer pause_timer_;
    asio::steady_timer auth_timer_;
    asio::steady_timer deadline_timer_;  // with a key: closes a connection not authenticated in time
    Clock::time_point opened_;
    // Requests that came while a failed auth waits out its delay (at most kMaxHeld).
    std::deque<std::pair<std::string, robot::FrameError>> held_;
    bool delaying_ = false;
    std::string pending_;     // replies not yet handed to the socket
    std::string inflight_;    // replies being written
    std::size_t written_ = 0; // bytes of inflight_ written so far
    asio::steady_timer progress_timer_;
    uint64_t progress_ = 0;   // bytes written since the start, for the write timeout
    uint64_t progress_seen_ = 0;
    int stuck_ticks_ = 0;
    Clock::time_point last_rx_;
    bool writing_ = false;
    bool paused_ = false;     // reading stopped until the backlog drains
    bool closing_ = false;    // send what is queued, then shut the connection
    bool closed_ = false;
    bool probation_ = false;
    char buf_[1024];
};

class Server {
public:
    // Listens on bind_address:port (port 0 picks a free one).
    Server(asio::io_context& io, robot::Robot& robot, const robot::RobotConfig& cfg,
           const std::string& bind_address, std::uint16_t port, AuthSettings auth = {});
    std::uint16_t port() const { return acceptor_.local_endpoint().port(); }
    std::size_t clients() const { return sessions_.size(); }
    void close_all();
    // Reading from a client pauses while its unsent replies exceed this (backpressure)...
    static constexpr std::size_t kMaxQueuedBytes = 64 * 1024;
    // ...and a client whose replies make no progress for kStuckTicks checks, kProgressTick
    // apart, is dropped. Counting checks instead of one deadline means a stall of the server
    // itself (no check runs while it is stalled) never closes a client that is reading.
    static constexpr std::chrono::milliseconds kProgressTick{1000};
    static constexpr int kStuckTicks = 3;
    // TCP keepalive: idle seconds, probe interval, probes before the peer counts as gone.
    static constexpr int kKeepIdleS = 3, kKeepIntervalS = 1, kKeepCount = 3;
    // While a failed auth waits for its answer (Admission paces them), the requests after
    // it wait too: up to kMaxHeld, then the connection closes.
    static constexpr std::size_t kMaxHeld = 16;
    // Who is admitted, who makes room, and how failed authentications are paced: the
    // portable policy (robot_core/admission.hpp). Probation: a handshake only, this long.
    static constexpr std::chrono::milliseconds kProbation{3000};

private:
    friend class Session;
    void accept();
    void on_accept_error(const std::error_code& ec);
    void admit(asio::ip::tcp::socket socket);
    std::vector<robot::Connection> connections() const;
    void make_room(const robot::Admission::Decision& d);  // closes the one it names
    bool promote(Session& s);  // a connection on probation authenticated: a slot, or false
    // When a failed authentication may be answered (the policy counts it).
    Clock::time_point next_failure_answer();
    void auth_succeeded() { admission_.auth_succeeded(); }
    void reject_busy(asio::ip::tcp::socket socket);
    void removed(int id);

    asio::io_context& io_;
    robot::Robot& robot_;
    const robot::RobotConfig& cfg_;
    AuthSettings auth_;
    asio::ip::tcp::acceptor acceptor_;
    asio::steady_timer backoff_timer_;
    std::chrono::milliseconds backoff_{0};
    std::map<int, std::shared_ptr<Session>> sessions_;
    int next_id_ = 1;
    robot::Admission admission_;
};

// Keepalive with short timers, so a vanished peer frees its slot in seconds.
void enable_keepalive(asio::ip::tcp::socket& socket, int idle_s, int interval_s, int count);

}  // namespace robot_net
