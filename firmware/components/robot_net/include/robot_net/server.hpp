// The Asio TCP server: line framing per client, one reply per request, bounded write queues.
// Shared by the ESP32 target and robot-sim. Every handler runs on the io_context's thread.
#pragma once

#include <asio.hpp>

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "robot_core/config.hpp"
#include "robot_core/line_framer.hpp"
#include "robot_core/robot.hpp"

namespace robot_net {

class Server;

class Session : public std::enable_shared_from_this<Session> {
public:
    Session(asio::ip::tcp::socket socket, Server& server, int id);
    void start();
    void close();
    int id() const { return id_; }

private:
    void read();
    void send(const std::string& text);
    void flush();
    void on_written();
    std::size_t backlog() const { return pending_.size() + inflight_.size(); }

    asio::ip::tcp::socket socket_;
    Server& server_;
    int id_;
    robot::LineFramer framer_;
    std::string pending_;     // replies not yet handed to the socket
    std::string inflight_;    // replies being written, all in one write
    asio::steady_timer write_timer_;
    bool writing_ = false;
    bool paused_ = false;     // reading stopped until the backlog drains
    bool closing_ = false;  // reply "ok" to close, then shut the connection
    bool closed_ = false;
    char buf_[1024];
};

class Server {
public:
    // Listens on bind_address:port (port 0 picks a free one).
    Server(asio::io_context& io, robot::Robot& robot, const robot::RobotConfig& cfg,
           const std::string& bind_address, std::uint16_t port);
    std::uint16_t port() const { return acceptor_.local_endpoint().port(); }
    std::size_t clients() const { return sessions_.size(); }
    void close_all();
    // Reading from a client pauses while its unsent replies exceed this (backpressure)...
    static constexpr std::size_t kMaxQueuedBytes = 64 * 1024;
    // ...and a client whose replies make no progress for this long is dropped.
    static constexpr std::chrono::milliseconds kWriteTimeout{3000};

private:
    friend class Session;
    void accept();
    void reject_busy(asio::ip::tcp::socket socket);
    void removed(int id);

    asio::io_context& io_;
    robot::Robot& robot_;
    const robot::RobotConfig& cfg_;
    asio::ip::tcp::acceptor acceptor_;
    std::map<int, std::shared_ptr<Session>> sessions_;
    int next_id_ = 1;
};

}  // namespace robot_net
