#pragma once
// Message transport between participants, behind a small interface: ZeroMQ over TCP on loopback
// (or a host the case names) for real runs, an in-process hub for unit tests.
#include <memory>
#include <string>

#include "coupling_lib/core/curve_keys.hpp"

namespace asperity::coupling {

class Transport {
 public:
  virtual ~Transport() = default;
  // Where peers reach this participant (e.g. tcp://127.0.0.1:41234).
  virtual std::string endpoint() const = 0;
  // Where peers on other hosts reach it ("" if it listens on loopback only).
  virtual std::string network_endpoint() const { return ""; }
  virtual void connect(const std::string& peer, const std::string& endpoint) = 0;
  virtual void send(const std::string& peer, const std::string& bytes) = 0;
  // Waits up to timeout_ms for one message; false on timeout. `sender` is the transport's idea
  // of who sent it.
  virtual bool receive(std::string& sender, std::string& bytes, int timeout_ms) = 0;
};

// Binds to `host` (default loopback) on a port the system chooses; the identity is `name`.
std::unique_ptr<Transport> make_zmq_transport(const std::string& name, const std::string& host = "127.0.0.1",
                                              std::size_t max_message_bytes = std::size_t(1) << 30);

struct ZmqTransportOptions {
  std::string name;
  std::string loopback = "127.0.0.1";  // peers on this host (plain TCP: it never leaves the host)
  std::string network_address;         // peers on other hosts: CURVE only ("": none)
  RunKeys keys;                        // required with a network address
  // Test facility: messages from other hosts are handed on this long after they arrived, as a
  // link of that one-way latency would (the lab's kernel has no netem). Each message is delayed
  // from its own arrival, so messages in flight overlap as on a real link.
  double network_delay_s = 0;
  std::size_t max_message_bytes = std::size_t(1) << 30;
};
// One socket on loopback and, with a network address, a CURVE-secured one there whose door
// admits only the keys of the run's participants; connections to loopback endpoints are plain,
// to others CURVE with the peer's key from `keys`.
std::unique_ptr<Transport> make_zmq_transport(const ZmqTransportOptions& options);

// In-process transport: participants of one process (threads) reach each other by name within
// `scope` (use the run id, so that concurrent tests do not mix).
std::unique_ptr<Transport> make_inproc_transport(const std::string& name, const std::string& scope);

}  // namespace asperity::coupling
