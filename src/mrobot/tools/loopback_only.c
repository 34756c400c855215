/*
 * Preload library: keeps every listening socket of a ROS 1 process on the loopback interface.
 *
 * ROS 1 binds roscpp's XML-RPC server (and rospy's, for some calls) to all interfaces
 * (INADDR_ANY), whatever ROS_IP or ROS_HOSTNAME say; only TCPROS follows ROS_IP. Anyone on the
 * LAN could then publish waypoints or call services of an unauthenticated node. With
 * LD_PRELOAD=libmrobot_loopback_only.so and MROBOT_LOOPBACK_ONLY=1 (scripts/env.sh sets both
 * when ROS_IP is 127.0.0.1, the default), a bind() to the wildcard address becomes a bind()
 * to 127.0.0.1 (or ::1); every other bind() is passed through unchanged.
 */
#define _GNU_SOURCE  // NOLINT(bugprone-reserved-identifier): glibc's feature-test macro (RTLD_NEXT)
#include <dlfcn.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>

typedef int (*bind_fn)(int, const struct sockaddr*, socklen_t);

int bind(int fd, const struct sockaddr* addr, socklen_t len) {
  static bind_fn real_bind = NULL;
  if (!real_bind) real_bind = (bind_fn)dlsym(RTLD_NEXT, "bind");
  const char* on = getenv("MROBOT_LOOPBACK_ONLY");
  if (on && strcmp(on, "1") == 0 && addr) {
    if (addr->sa_family == AF_INET && len >= (socklen_t)sizeof(struct sockaddr_in)) {
      struct sockaddr_in a;
      memcpy(&a, addr, sizeof a);
      if (a.sin_addr.s_addr == htonl(INADDR_ANY)) {
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        return real_bind(fd, (const struct sockaddr*)&a, sizeof a);
      }
    } else if (addr->sa_family == AF_INET6 && len >= (socklen_t)sizeof(struct sockaddr_in6)) {
      struct sockaddr_in6 a;
      memcpy(&a, addr, sizeof a);
      if (memcmp(&a.sin6_addr, &in6addr_any, sizeof(struct in6_addr)) == 0) {
        a.sin6_addr = in6addr_loopback;
        return real_bind(fd, (const struct sockaddr*)&a, sizeof a);
      }
    }
  }
  return real_bind(fd, addr, len);
}
