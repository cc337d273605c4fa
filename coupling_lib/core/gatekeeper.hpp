#pragma once
// The door of a CURVE-secured coupling socket: answers ZeroMQ's authentication requests (ZAP,
// RFC 27) with "yes" only for the public keys of this run's participants, and watches the
// socket's handshakes, so that every refused peer, whether it lacks CURVE or holds a key of no
// participant, is logged and the run goes on. A thread of its own, so that a participant busy
// solving still answers (a handshake waits for the answer).
#include <atomic>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <zmq.hpp>

#include "base/log.hpp"

namespace asperity::coupling {

class Gatekeeper {
 public:
  // `allowed` maps public keys (Z85) to the participant they belong to. Binds ZAP in `ctx`: make
  // it before the socket it guards binds.
  Gatekeeper(zmq::context_t& ctx, std::map<std::string, std::string> allowed, const std::string& owner);
  ~Gatekeeper();
  Gatekeeper(const Gatekeeper&) = delete;
  Gatekeeper& operator=(const Gatekeeper&) = delete;
  // Watches the handshakes of `socket` (call once, after it is made, before it binds).
  void watch(zmq::socket_t& socket);
  int refused() const { return refused_; }

 private:
  void serve();
  void answer_zap();
  void report_handshake();
  zmq::context_t& ctx_;
  std::map<std::string, std::string> allowed_;
  zmq::socket_t zap_;
  zmq::socket_t monitor_;
  bool watching_ = false;
  std::atomic<bool> stop_{false};
  std::atomic<int> refused_{0};
  std::thread thread_;
  Logger log_;
};

}  // namespace asperity::coupling
