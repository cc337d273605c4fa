#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <deque>
#include <map>
#include <memory>
#include <zmq.hpp>

#include "coupling_lib/core/errors.hpp"
#include "coupling_lib/core/gatekeeper.hpp"
#include "coupling_lib/core/transport.hpp"

namespace asperity::coupling {
namespace {

// Plain TCP only to the loopback socket (127.0.0.1, ::1); any other address, even 127.0.0.2, is
// treated as the network (CURVE), which the unit tests use.
bool is_loopback_endpoint(const std::string& e) {
  return e.rfind("tcp://127.0.0.1:", 0) == 0 || e.rfind("tcp://[::1]:", 0) == 0;
}

// One ROUTER socket per listening address receives from every peer (the peer's DEALER identity is
// its name); one DEALER per peer sends.
class ZmqTransport final : public Transport {
 public:
  explicit ZmqTransport(ZmqTransportOptions o) : o_(std::move(o)), ctx_(1), router_(ctx_, zmq::socket_type::router) {
    // A peer that vanishes mid-write must not kill this process: errors are handled in-band.
    std::signal(SIGPIPE, SIG_IGN);
    // Every exchange allocates and frees message-sized buffers. With glibc's defaults, buffers
    // above 128 KiB are mmapped and freed memory is trimmed back to the system, so each message
    // pays fresh page faults: measured 1.0 ms instead of 0.18 ms for the round trip of 1e4 doubles
    // on the CI machine, 162 ms instead of 9.7 ms for 1e6 (bench/README.md). Keep them instead.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_TOP_PAD, 16 << 20);
    endpoint_ = bind(router_, o_.loopback);
    if (o_.network_address.empty()) return;
    if (o_.keys.empty())
      throw CouplingError("'" + o_.name + "' listens on " + o_.network_address +
                          " but has no CURVE keys: a socket that leaves loopback is always secured (the "
                          "orchestrator hands each participant its keys file, ASPERITY_CURVE_KEYS)");
    std::map<std::string, std::string> allowed;
    for (const auto& [peer, key] : o_.keys.peers) allowed[key] = peer;
    gatekeeper_ = std::make_unique<Gatekeeper>(ctx_, allowed, o_.name);
    net_router_ = std::make_unique<zmq::socket_t>(ctx_, zmq::socket_type::router);
    net_router_->set(zmq::sockopt::curve_server, 1);
    net_router_->set(zmq::sockopt::curve_secretkey, o_.keys.own.secret_key);
    net_router_->set(zmq::sockopt::curve_publickey, o_.keys.own.public_key);
    gatekeeper_->watch(*net_router_);
    network_endpoint_ = bind(*net_router_, o_.network_address);
  }
  ~ZmqTransport() override {
    for (auto& [peer, s] : dealers_) s.close();
    gatekeeper_.reset();
    if (net_router_) net_router_->close();
    router_.close();
  }
  std::string endpoint() const override { return endpoint_; }
  std::string network_endpoint() const override { return network_endpoint_; }
  void connect(const std::string& peer, const std::string& endpoint) override {
    if (dealers_.count(peer)) return;
    zmq::socket_t s(ctx_, zmq::socket_type::dealer);
    s.set(zmq::sockopt::routing_id, o_.name);
    s.set(zmq::sockopt::linger, 500);  // let the last messages (goodbye) leave at exit
    s.set(zmq::sockopt::sndhwm, 0);
    s.set(zmq::sockopt::sndbuf, 4 << 20);
    if (!is_loopback_endpoint(endpoint)) {
      auto key = o_.keys.peers.find(peer);
      if (o_.keys.empty() || key == o_.keys.peers.end())
        throw CouplingError("'" + o_.name + "' would reach '" + peer + "' at " + endpoint +
                            ", off this host, but holds no CURVE key of it; connections that leave "
                            "loopback are always secured (run it through the orchestrator with a hosts file)");
      s.set(zmq::sockopt::curve_serverkey, key->second);
      s.set(zmq::sockopt::curve_publickey, o_.keys.own.public_key);
      s.set(zmq::sockopt::curve_secretkey, o_.keys.own.secret_key);
    }
    s.connect(endpoint);
    dealers_.emplace(peer, std::move(s));
  }
  void send(const std::string& peer, const std::string& bytes) override {
    auto it = dealers_.find(peer);
    if (it == dealers_.end()) throw CouplingError("no connection to participant '" + peer + "'");
    it->second.send(zmq::buffer(bytes), zmq::send_flags::none);
  }
  bool receive(std::string& sender, std::string& bytes, int timeout_ms) override {
    if (o_.network_delay_s <= 0) return receive_now(sender, bytes, timeout_ms);
    const auto until = Clock::now() + std::chrono::milliseconds(timeout_ms);
    for (;;) {
      const auto now = Clock::now();
      if (!delayed_.empty() && delayed_.front().due <= now) {
        sender = std::move(delayed_.front().sender);
        bytes = std::move(delayed_.front().bytes);
        delayed_.pop_front();
        return true;
      }
      if (now >= until) return false;
      auto wait = until - now;
      if (!delayed_.empty()) wait = std::min(wait, delayed_.front().due - now);
      const int ms = int(std::chrono::duration_cast<std::chrono::microseconds>(wait).count() / 1000);
      Delayed d;
      bool from_network = false;
      if (!receive_now(d.sender, d.bytes, std::max(ms, 0), &from_network)) continue;
      if (!from_network) return sender = std::move(d.sender), bytes = std::move(d.bytes), true;
      d.due = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o_.network_delay_s));
      delayed_.push_back(std::move(d));
    }
  }

 private:
  std::string bind(zmq::socket_t& s, const std::string& host) {
    s.set(zmq::sockopt::linger, 0);
    s.set(zmq::sockopt::maxmsgsize, int64_t(o_.max_message_bytes));
    s.set(zmq::sockopt::rcvhwm, 0);
    s.set(zmq::sockopt::rcvbuf, 4 << 20);  // large messages in few segments
    try {
      s.bind("tcp://" + host + ":*");
    } catch (const zmq::error_t& e) {
      throw CouplingError("cannot bind a coupling socket on " + host + ": " + e.what() +
                          (host == "127.0.0.1" ? "" : " (is it an address of this host?)"));
    }
    return s.get(zmq::sockopt::last_endpoint);
  }
  bool read(zmq::socket_t& s, bool from_network, std::string& sender, std::string& bytes) {
    zmq::message_t id, payload;
    if (!s.recv(id, zmq::recv_flags::none)) return false;
    sender = id.to_string();
    // A ROUTER frame pair: identity, then the payload. Extra frames are malformed input.
    if (!id.more()) {
      bytes.clear();
      return true;
    }
    (void)s.recv(payload, zmq::recv_flags::none);
    bytes.assign(static_cast<const char*>(payload.data()), payload.size());
    while (payload.more()) (void)s.recv(payload, zmq::recv_flags::none);
    // Off loopback the sender is who its key says it is (the door named it), whatever it calls
    // itself: a participant cannot speak for another.
    if (from_network) {
      const char* user = nullptr;
      try {
        user = payload.gets("User-Id");
      } catch (const zmq::error_t&) {
      }
      if (!user || sender != user) sender = std::string("(key of ") + (user ? user : "?") + ", calling itself " + sender + ")";
    }
    return true;
  }

  bool receive_now(std::string& sender, std::string& bytes, int timeout_ms, bool* network = nullptr) {
    zmq::pollitem_t items[2] = {{router_.handle(), 0, ZMQ_POLLIN, 0},
                                {net_router_ ? net_router_->handle() : nullptr, 0, ZMQ_POLLIN, 0}};
    if (zmq::poll(items, net_router_ ? 2 : 1, std::chrono::milliseconds(timeout_ms)) == 0) return false;
    const bool from_network = !(items[0].revents & ZMQ_POLLIN);
    if (network) *network = from_network;
    return read(from_network ? *net_router_ : router_, from_network, sender, bytes);
  }

  using Clock = std::chrono::steady_clock;
  struct Delayed {
    Clock::time_point due;
    std::string sender, bytes;
  };
  std::deque<Delayed> delayed_;
  ZmqTransportOptions o_;
  std::string endpoint_, network_endpoint_;
  zmq::context_t ctx_;
  zmq::socket_t router_;
  std::unique_ptr<Gatekeeper> gatekeeper_;
  std::unique_ptr<zmq::socket_t> net_router_;
  std::map<std::string, zmq::socket_t> dealers_;
};

}  // namespace

std::unique_ptr<Transport> make_zmq_transport(const std::string& name, const std::string& host,
                                              std::size_t max_message_bytes) {
  ZmqTransportOptions o;
  o.name = name;
  o.loopback = host;
  o.max_message_bytes = max_message_bytes;
  return std::make_unique<ZmqTransport>(std::move(o));
}

std::unique_ptr<Transport> make_zmq_transport(const ZmqTransportOptions& options) {
  return std::make_unique<ZmqTransport>(options);
}

}  // namespace asperity::coupling
