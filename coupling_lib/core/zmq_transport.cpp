#include <malloc.h>

#include <csignal>
#include <map>
#include <zmq.hpp>

#include "coupling_lib/core/errors.hpp"
#include "coupling_lib/core/transport.hpp"

namespace asperity::coupling {
namespace {

// One ROUTER socket receives from every peer (the peer's DEALER identity is its name); one
// DEALER per peer sends.
class ZmqTransport final : public Transport {
 public:
  ZmqTransport(const std::string& name, const std::string& host, std::size_t max_bytes)
      : name_(name), ctx_(1), router_(ctx_, zmq::socket_type::router) {
    // A peer that vanishes mid-write must not kill this process: errors are handled in-band.
    std::signal(SIGPIPE, SIG_IGN);
    // Every exchange allocates and frees message-sized buffers. With glibc's defaults, buffers
    // above 128 KiB are mmapped and freed memory is trimmed back to the system, so each message
    // pays fresh page faults: measured 1.0 ms instead of 0.18 ms for the round trip of 1e4 doubles
    // on the CI machine, 162 ms instead of 9.7 ms for 1e6 (bench/README.md). Keep them instead.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_TOP_PAD, 16 << 20);
    router_.set(zmq::sockopt::linger, 0);
    router_.set(zmq::sockopt::maxmsgsize, int64_t(max_bytes));
    router_.set(zmq::sockopt::rcvhwm, 0);
    router_.set(zmq::sockopt::rcvbuf, 4 << 20);  // large messages in few segments
    try {
      router_.bind("tcp://" + host + ":*");
    } catch (const zmq::error_t& e) {
      throw CouplingError("cannot bind a coupling socket on " + host + ": " + e.what());
    }
    endpoint_ = router_.get(zmq::sockopt::last_endpoint);
  }
  ~ZmqTransport() override {
    for (auto& [peer, s] : dealers_) s.close();
    router_.close();
  }
  std::string endpoint() const override { return endpoint_; }
  void connect(const std::string& peer, const std::string& endpoint) override {
    if (dealers_.count(peer)) return;
    zmq::socket_t s(ctx_, zmq::socket_type::dealer);
    s.set(zmq::sockopt::routing_id, name_);
    s.set(zmq::sockopt::linger, 500);  // let the last messages (goodbye) leave at exit
    s.set(zmq::sockopt::sndhwm, 0);
    s.set(zmq::sockopt::sndbuf, 4 << 20);
    s.connect(endpoint);
    dealers_.emplace(peer, std::move(s));
  }
  void send(const std::string& peer, const std::string& bytes) override {
    auto it = dealers_.find(peer);
    if (it == dealers_.end()) throw CouplingError("no connection to participant '" + peer + "'");
    it->second.send(zmq::buffer(bytes), zmq::send_flags::none);
  }
  bool receive(std::string& sender, std::string& bytes, int timeout_ms) override {
    zmq::pollitem_t item{router_.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, std::chrono::milliseconds(timeout_ms)) == 0) return false;
    zmq::message_t id, payload;
    if (!router_.recv(id, zmq::recv_flags::none)) return false;
    sender = id.to_string();
    // A ROUTER frame pair: identity, then the payload. Extra frames are malformed input.
    if (!id.more()) {
      bytes.clear();
      return true;
    }
    (void)router_.recv(payload, zmq::recv_flags::none);
    bytes.assign(static_cast<const char*>(payload.data()), payload.size());
    while (payload.more()) (void)router_.recv(payload, zmq::recv_flags::none);
    return true;
  }

 private:
  std::string name_, endpoint_;
  zmq::context_t ctx_;
  zmq::socket_t router_;
  std::map<std::string, zmq::socket_t> dealers_;
};

}  // namespace

std::unique_ptr<Transport> make_zmq_transport(const std::string& name, const std::string& host,
                                              std::size_t max_message_bytes) {
  return std::make_unique<ZmqTransport>(name, host, max_message_bytes);
}

}  // namespace asperity::coupling
