#include "robot_net/server.hpp"

#include <utility>

namespace robot_net {

Session::Session(asio::ip::tcp::socket socket, Server& server, int id)
    : socket_(std::move(socket)), server_(server), id_(id), framer_(server.cfg_.max_line),
      write_timer_(server.io_) {}

void Session::start() { read(); }

void Session::read() {
    auto self = shared_from_this();
    socket_.async_read_some(asio::buffer(buf_), [this, self](std::error_code ec, std::size_t n) {
        if (ec) {
            close();
            return;
        }
        framer_.feed(buf_, n, [this](std::string_view line, robot::FrameError err) {
            if (closing_ || closed_) return;  // nothing is answered after close
            robot::Reply r = err == robot::FrameError::None ? server_.robot_.handle(id_, line)
                                                           : robot::Robot::frame_error(err);
            if (r.close) closing_ = true;
            send(r.text);
        });
        if (closing_ || closed_) return;
        if (backlog() > Server::kMaxQueuedBytes) paused_ = true;  // resumes in on_written
        else read();
    });
}

void Session::send(const std::string& text) {
    pending_ += text;
    pending_.push_back('\n');
    if (!writing_) flush();
}

void Session::flush() {
    if (closed_) return;
    if (pending_.empty()) {
        writing_ = false;
        if (closing_) close();
        return;
    }
    writing_ = true;
    inflight_.swap(pending_);
    pending_.clear();
    auto self = shared_from_this();
    write_timer_.expires_after(Server::kWriteTimeout);
    write_timer_.async_wait([this, self](std::error_code ec) {
        if (!ec) close();  // no progress: the client stopped reading
    });
    asio::async_write(socket_, asio::buffer(inflight_), [this, self](std::error_code ec, std::size_t) {
        write_timer_.cancel();
        if (ec) {
            close();
            return;
        }
        on_written();
    });
}

void Session::on_written() {
    inflight_.clear();
    flush();
    if (paused_ && !closed_ && !closing_ && backlog() <= Server::kMaxQueuedBytes / 2) {
        paused_ = false;
        read();
    }
}

void Session::close() {
    if (closed_) return;
    closed_ = true;
    write_timer_.cancel();
    std::error_code ignored;
    socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
    socket_.close(ignored);
    server_.removed(id_);
}

Server::Server(asio::io_context& io, robot::Robot& robot, const robot::RobotConfig& cfg,
               const std::string& bind_address, std::uint16_t port)
    : io_(io), robot_(robot), cfg_(cfg),
      acceptor_(io, asio::ip::tcp::endpoint(asio::ip::make_address(bind_address), port)) {
    accept();
}

void Server::accept() {
    acceptor_.async_accept([this](std::error_code ec, asio::ip::tcp::socket socket) {
        if (ec) {
            if (ec != asio::error::operation_aborted) accept();
            return;
        }
        std::error_code ignored;
        socket.set_option(asio::ip::tcp::no_delay(true), ignored);
        if (static_cast<int>(sessions_.size()) >= cfg_.max_clients) {
            reject_busy(std::move(socket));
        } else {
            const int id = next_id_++;
            auto s = std::make_shared<Session>(std::move(socket), *this, id);
            sessions_[id] = s;
            robot_.set_clients(static_cast<int>(sessions_.size()));
            s->start();
        }
        accept();
    });
}

void Server::reject_busy(asio::ip::tcp::socket socket) {
    auto sock = std::make_shared<asio::ip::tcp::socket>(std::move(socket));
    auto msg = std::make_shared<std::string>("error busy\n");
    asio::async_write(*sock, asio::buffer(*msg), [sock, msg](std::error_code, std::size_t) {
        std::error_code ignored;
        sock->shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
        sock->close(ignored);
    });
}

void Server::removed(int id) {
    auto it = sessions_.find(id);
    if (it == sessions_.end()) return;
    auto keep = it->second;  // the session lives until its handlers finish
    sessions_.erase(it);
    robot_.set_clients(static_cast<int>(sessions_.size()));
    robot_.client_disconnected(id);
}

void Server::close_all() {
    std::error_code ignored;
    acceptor_.close(ignored);
    auto copy = sessions_;
    for (auto& [id, s] : copy) s->close();
}

}  // namespace robot_net
