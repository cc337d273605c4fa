#pragma once
// Message transport between participants, behind a small interface: ZeroMQ over TCP on loopback
// (or a host the case names) for real runs, an in-process hub for unit tests.
#include <memory>
#include <string>

namespace asperity::coupling {

class Transport {
 public:
  virtual ~Transport() = default;
  // Where peers reach this participant (e.g. tcp://127.0.0.1:41234).
  virtual std::string endpoint() const = 0;
  virtual void connect(const std::string& peer, const std::string& endpoint) = 0;
  virtual void send(const std::string& peer, const std::string& bytes) = 0;
  // Waits up to timeout_ms for one message; false on timeout. `sender` is the transport's idea
  // of who sent it.
  virtual bool receive(std::string& sender, std::string& bytes, int timeout_ms) = 0;
};

// Binds to `host` (default loopback) on a port the system chooses; the identity is `name`.
std::unique_ptr<Transport> make_zmq_transport(const std::string& name, const std::string& host = "127.0.0.1",
                                              std::size_t max_message_bytes = std::size_t(1) << 30);

// In-process transport: participants of one process (threads) reach each other by name within
// `scope` (use the run id, so that concurrent tests do not mix).
std::unique_ptr<Transport> make_inproc_transport(const std::string& name, const std::string& scope);

}  // namespace asperity::coupling
