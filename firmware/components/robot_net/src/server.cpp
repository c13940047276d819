#include "robot_net/server.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace robot_net {

Session::Session(asio::ip::tcp::socket socket, Server& server, int id)
    : socket_(std::move(socket)), server_(server), id_(id),
      // with a key, a sealed line carries its sequence number and tag on top of the command
      framer_(server.auth_.key.empty() ? server.cfg_.max_line
                                       : robot::AuthGate::raw_limit(server.cfg_.max_line),
              server.auth_.key.empty() || server.auth_.seed_allowed),
      gate_(server.auth_.key, server.auth_.crypto), pause_timer_(server.io_),
      auth_timer_(server.io_), deadline_timer_(server.io_), opened_(Clock::now()),
      progress_timer_(server.io_), last_rx_(Clock::now()) {}

void Session::start() {
    if (gate_.required()) {  // authenticate within auth_timeout_ms, or the slot goes
        auto self = shared_from_this();
        deadline_timer_.expires_after(probation_ ? Server::kProbation
                                                 : std::chrono::milliseconds(server_.cfg_.auth_timeout_ms));
        deadline_timer_.async_wait([this, self](std::error_code ec) {
            if (!ec && !closed_ && !gate_.authenticated()) close_with("error auth timeout");
        });
    }
    read();
}

std::string Session::peer() const {
    std::error_code ec;
    const auto ep = socket_.remote_endpoint(ec);
    return ec ? std::string("?") : ep.address().to_string() + ":" + std::to_string(ep.port());
}

void Session::read() {
    auto self = shared_from_this();
    socket_.async_read_some(asio::buffer(buf_), [this, self](std::error_code ec, std::size_t n) {
        if (ec) {
            close();
            return;
        }
        on_bytes(n);
        if (closing_ || closed_) return;
        if (delaying_ || backlog() > Server::kMaxQueuedBytes) paused_ = true;  // resumed later
        else read();
    });
}

void Session::on_bytes(std::size_t n) {
    last_rx_ = Clock::now();
    const bool wait = framer_.feed(buf_, n, [this](std::string_view line, robot::FrameError err) {
        handle(line, err);
    });
    if (wait) arm_pause();
}

void Session::handle(std::string_view line, robot::FrameError err) {
    if (closing_ || closed_) return;  // nothing is answered after close
    if (!delaying_) {
        serve(line, err);
        return;
    }
    if (held_.size() >= Server::kMaxHeld) {
        close();
        return;
    }
    held_.emplace_back(std::string(line), err);
}

void Session::serve(std::string_view line, robot::FrameError err) {
    if (err != robot::FrameError::None) {
        if (gate_.sealed()) broken("error session broken: a line too long to check");
        else send(robot::Robot::frame_error(err).text);
        return;
    }
    const std::string_view cmd = line.substr(0, line.find(' '));
    if (probation_ && !gate_.authenticated() && cmd != "hello" && cmd != "auth" && cmd != "close") {
        close_with("error busy");  // only a handshake until it has a slot
        return;
    }
    if (framer_.framing() == robot::Framing::Seed && (cmd == "hello" || cmd == "auth")) {
        send("error authentication needs line framing");
        return;
    }
    const robot::AuthGate::Result g = gate_.on_request(line);
    switch (g.verdict) {
    case robot::AuthGate::Verdict::Reply: send(g.text); return;
    case robot::AuthGate::Verdict::Authenticated: authenticated(g.text); return;
    case robot::AuthGate::Verdict::Broken: broken(g.text); return;
    case robot::AuthGate::Verdict::Fail:
    case robot::AuthGate::Verdict::FailClose: delay_failure(g); return;
    case robot::AuthGate::Verdict::Serve: break;
    }
    if (g.body.size() > server_.cfg_.max_line) {
        send(robot::Robot::frame_error(robot::FrameError::TooLong).text);
        return;
    }
    robot::Reply r = server_.robot_.handle(id_, g.body);
    if (r.close) closing_ = true;
    send(r.text);
}

// The key was right: the proof goes back unsealed, every later line is sealed.
void Session::authenticated(const std::string& ok_proof) {
    deadline_timer_.cancel();
    server_.auth_succeeded();
    if (probation_ && !server_.promote(*this)) {
        close_with("error busy", Seal::No);  // every slot holds an authenticated client
        return;
    }
    send_raw(ok_proof);
}

// Someone between the client and the robot changed, dropped, injected or replayed a line:
// stop the robot, say why (unsealed: the session cannot be trusted), and close.
void Session::broken(const std::string& text) {
    std::fprintf(stderr, "robot_net: session from %s broken (a line failed its seal): stopping\n",
                 peer().c_str());
    server_.robot_.handle(id_, "stop");
    held_.clear();
    close_with(text, Seal::No);
}

// A failed auth is answered when the admission policy paces it, and nothing after it is
// served before; the last allowed failure closes the connection.
void Session::delay_failure(const robot::AuthGate::Result& result) {
    delaying_ = true;
    auto self = shared_from_this();
    const bool last = result.verdict == robot::AuthGate::Verdict::FailClose;
    auth_timer_.expires_at(server_.next_failure_answer());
    std::fprintf(stderr, "robot_net: authentication failed from %s (%d in a row on the robot)\n",
                 peer().c_str(), server_.admission_.failures_in_a_row());
    auth_timer_.async_wait([this, self, text = result.text, last](std::error_code ec) {
        if (ec || closed_) return;
        delaying_ = false;
        if (last) {
            held_.clear();
            close_with(text);
            return;
        }
        send(text);
        while (!held_.empty() && !delaying_ && !closing_ && !closed_) {
            auto [line, err] = std::move(held_.front());
            held_.pop_front();
            serve(line, err);
        }
        resume_reading();
    });
}

void Session::resume_reading() {
    if (!paused_ || delaying_ || closed_ || closing_ || backlog() > Server::kMaxQueuedBytes / 2) return;
    paused_ = false;
    read();
}

void Session::arm_pause() {
    auto self = shared_from_this();
    // the first chunk waits longer: a newline client's first line split by the network is
    // not taken for seed commands unless its pieces are this far apart
    const bool first = framer_.framing() == robot::Framing::Undecided;
    pause_timer_.expires_after(std::chrono::milliseconds(first ? server_.cfg_.seed_first_pause_ms
                                                               : server_.cfg_.seed_pause_ms));
    pause_timer_.async_wait([this, self](std::error_code ec) {
        if (ec || closed_) return;
        framer_.pause([this](std::string_view line, robot::FrameError err) {
            if (framer_.framing() == robot::Framing::Seed) server_.robot_.set_seed_client(id_);
            handle(line, err);
        });
    });
}

void Session::send(const std::string& text) { send_raw(gate_.outgoing(text)); }

void Session::send_raw(const std::string& text) {
    if (closed_) return;
    pending_ += text;
    if (framer_.framing() != robot::Framing::Seed) pending_.push_back('\n');  // seed: bare replies
    if (!writing_) flush();
}

void Session::close_with(const std::string& text, Seal seal) {
    if (closed_ || closing_) return;
    closing_ = true;
    send_raw(seal == Seal::Yes ? gate_.outgoing(text) : text);
}

void Session::flush() {
    if (closed_) return;
    if (pending_.empty()) {
        writing_ = false;
        progress_timer_.cancel();
        if (closing_) close();
        return;
    }
    const bool was_writing = writing_;
    writing_ = true;
    inflight_.swap(pending_);
    pending_.clear();
    written_ = 0;
    if (!was_writing) {
        stuck_ticks_ = 0;
        progress_seen_ = progress_;
        watch_progress();
    }
    write_some();
}

void Session::write_some() {
    auto self = shared_from_this();
    socket_.async_write_some(asio::buffer(inflight_.data() + written_, inflight_.size() - written_),
                             [this, self](std::error_code ec, std::size_t n) {
        if (ec) {
            close();
            return;
        }
        written_ += n;
        progress_ += n;
        if (written_ < inflight_.size()) {
            write_some();
            return;
        }
        inflight_.clear();
        written_ = 0;
        flush();
        resume_reading();
    });
}

void Session::watch_progress() {
    auto self = shared_from_this();
    progress_timer_.expires_after(Server::kProgressTick);
    progress_timer_.async_wait([this, self](std::error_code ec) {
        if (ec || closed_ || !writing_) return;
        stuck_ticks_ = progress_ == progress_seen_ ? stuck_ticks_ + 1 : 0;
        progress_seen_ = progress_;
        if (stuck_ticks_ >= Server::kStuckTicks) {
            close();  // the client stopped reading
            return;
        }
        watch_progress();
    });
}

void Session::close() {
    if (closed_) return;
    closed_ = true;
    pause_timer_.cancel();
    auth_timer_.cancel();
    deadline_timer_.cancel();
    progress_timer_.cancel();
    std::error_code ignored;
    socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
    socket_.close(ignored);
    server_.removed(id_);
}

Server::Server(asio::io_context& io, robot::Robot& robot, const robot::RobotConfig& cfg,
               const std::string& bind_address, std::uint16_t port, AuthSettings auth)
    : io_(io), robot_(robot), cfg_(cfg), auth_(std::move(auth)),
      acceptor_(io, asio::ip::tcp::endpoint(asio::ip::make_address(bind_address), port)),
      backoff_timer_(io), admission_(cfg.max_clients, !auth_.key.empty(), cfg.idle_evict_ms) {
    if (!auth_.key.empty() && auth_.crypto == nullptr)
        throw std::invalid_argument("robot_net::Server: a key needs an AuthCrypto");
    robot_.set_auth_required(!auth_.key.empty());
    accept();
}

void Server::accept() {
    acceptor_.async_accept([this](std::error_code ec, asio::ip::tcp::socket socket) {
        if (ec) {
            on_accept_error(ec);
            return;
        }
        backoff_ = std::chrono::milliseconds(0);
        admit(std::move(socket));
        accept();
    });
}

// Out of descriptors or memory: the pending connection stays queued and accept() would fail
// again at once, so wait (100 ms, doubling to 1 s) instead of spinning a core.
void Server::on_accept_error(const std::error_code& ec) {
    if (ec == asio::error::operation_aborted || !acceptor_.is_open()) return;
    backoff_ = std::min(std::chrono::milliseconds(1000),
                        std::max(std::chrono::milliseconds(100), backoff_ * 2));
    backoff_timer_.expires_after(backoff_);
    backoff_timer_.async_wait([this](std::error_code e) {
        if (!e) accept();
    });
}

namespace {

uint64_t ms(Clock::time_point t) {
    return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count());
}

}  // namespace

std::vector<robot::Connection> Server::connections() const {
    std::vector<robot::Connection> out;
    out.reserve(sessions_.size());
    for (const auto& [id, s] : sessions_)
        out.push_back({id, s->authenticated(), s->on_probation(), s->failures(), ms(s->opened()),
                       ms(s->last_request())});
    return out;
}

void Server::make_room(const robot::Admission::Decision& d) {
    if (!d.evict) return;
    auto it = sessions_.find(*d.evict);
    if (it == sessions_.end()) return;
    auto s = it->second;
    s->close_with(d.why);
    removed(s->id());  // its slot is free now; the socket closes once the reply is out
}

void Server::admit(asio::ip::tcp::socket socket) {
    std::error_code ignored;
    socket.set_option(asio::ip::tcp::no_delay(true), ignored);
    enable_keepalive(socket, kKeepIdleS, kKeepIntervalS, kKeepCount);
    const robot::Admission::Decision d = admission_.admit(connections(), ms(Clock::now()));
    if (d.verdict == robot::Admission::Verdict::Busy) {
        reject_busy(std::move(socket));
        return;
    }
    make_room(d);
    const int id = next_id_++;
    auto s = std::make_shared<Session>(std::move(socket), *this, id);
    if (d.verdict == robot::Admission::Verdict::Probation) s->set_probation();
    sessions_[id] = s;
    robot_.set_clients(static_cast<int>(sessions_.size()));
    s->start();
}

bool Server::promote(Session& s) {
    const robot::Admission::Decision d = admission_.promote(s.id(), connections(), ms(Clock::now()));
    if (d.verdict == robot::Admission::Verdict::Busy) return false;
    s.clear_probation();
    make_room(d);
    return true;
}

Clock::time_point Server::next_failure_answer() {
    return Clock::time_point(std::chrono::milliseconds(admission_.next_failure_answer(ms(Clock::now()))));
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
    backoff_timer_.cancel();
    auto copy = sessions_;
    for (auto& [id, s] : copy) s->close();
}

}  // namespace robot_net
