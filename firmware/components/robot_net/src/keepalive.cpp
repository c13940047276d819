#include <asio.hpp>

#if defined(ESP_PLATFORM)
#include "lwip/sockets.h"
#else
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#endif

#include "robot_net/server.hpp"

namespace robot_net {

void enable_keepalive(asio::ip::tcp::socket& socket, int idle_s, int interval_s, int count) {
    std::error_code ignored;
    socket.set_option(asio::socket_base::keep_alive(true), ignored);
    const int fd = socket.native_handle();
#if defined(TCP_KEEPIDLE) && defined(TCP_KEEPINTVL) && defined(TCP_KEEPCNT)
    setsockopt(fd, IPPROTO_TCP, TCP_KEEPIDLE, &idle_s, sizeof idle_s);
    setsockopt(fd, IPPROTO_TCP, TCP_KEEPINTVL, &interval_s, sizeof interval_s);
    setsockopt(fd, IPPROTO_TCP, TCP_KEEPCNT, &count, sizeof count);
#else
    (void)fd; (void)idle_s; (void)interval_s; (void)count;
#endif
}

}  // namespace robot_net
