#include "coupling_lib/core/gatekeeper.hpp"

#include <cstring>

namespace asperity::coupling {
namespace {
constexpr const char* kMonitorEndpoint = "inproc://asperity-handshakes";

std::string z85_of(const zmq::message_t& key) {
  if (key.size() != 32) return "";
  char text[41] = {0};
  zmq_z85_encode(text, static_cast<const uint8_t*>(key.data()), 32);
  return text;
}
}  // namespace

Gatekeeper::Gatekeeper(zmq::context_t& ctx, std::map<std::string, std::string> allowed, const std::string& owner)
    : ctx_(ctx), allowed_(std::move(allowed)), zap_(ctx, zmq::socket_type::rep), log_("coupling:" + owner) {
  zap_.set(zmq::sockopt::linger, 0);
  zap_.bind("inproc://zeromq.zap.01");
}

Gatekeeper::~Gatekeeper() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void Gatekeeper::watch(zmq::socket_t& socket) {
  const int events = ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL | ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL;
  if (zmq_socket_monitor(socket.handle(), kMonitorEndpoint, events) != 0)
    throw zmq::error_t();
  monitor_ = zmq::socket_t(ctx_, zmq::socket_type::pair);
  monitor_.set(zmq::sockopt::linger, 0);
  monitor_.connect(kMonitorEndpoint);
  watching_ = true;
  thread_ = std::thread([this] { serve(); });
}

void Gatekeeper::serve() {
  while (!stop_) {
    zmq::pollitem_t items[2] = {{zap_.handle(), 0, ZMQ_POLLIN, 0}, {monitor_.handle(), 0, ZMQ_POLLIN, 0}};
    if (zmq::poll(items, watching_ ? 2 : 1, std::chrono::milliseconds(100)) <= 0) continue;
    if (items[0].revents & ZMQ_POLLIN) answer_zap();
    if (items[1].revents & ZMQ_POLLIN) report_handshake();
  }
  zap_.close();
  monitor_.close();
}

// A ZAP request: version, request id, domain, address, routing id, mechanism, credentials.
void Gatekeeper::answer_zap() {
  std::vector<zmq::message_t> frames;
  do {
    frames.emplace_back();
    if (!zap_.recv(frames.back(), zmq::recv_flags::none)) return;
  } while (frames.back().more());
  const bool well_formed = frames.size() >= 7 && frames[0].to_string() == "1.0";
  const std::string address = frames.size() > 3 ? frames[3].to_string() : "?";
  const std::string mechanism = frames.size() > 5 ? frames[5].to_string() : "?";
  std::string user, why;
  if (!well_formed) {
    why = "a malformed authentication request";
  } else if (mechanism != "CURVE") {
    why = "mechanism " + mechanism + " instead of CURVE";
  } else {
    auto it = allowed_.find(z85_of(frames[6]));
    if (it != allowed_.end()) user = it->second;
    else why = "its key (" + z85_of(frames[6]) + ") belongs to no participant of this run";
  }
  const bool ok = !user.empty();
  if (!ok) {
    ++refused_;
    log_.warn("refused a connection from " + address + ": " + why);
  }
  const std::string request_id = frames.size() > 1 ? frames[1].to_string() : "";
  zap_.send(zmq::buffer(std::string("1.0")), zmq::send_flags::sndmore);
  zap_.send(zmq::buffer(request_id), zmq::send_flags::sndmore);
  zap_.send(zmq::buffer(std::string(ok ? "200" : "400")), zmq::send_flags::sndmore);
  zap_.send(zmq::buffer(std::string(ok ? "OK" : "not a participant of this run")), zmq::send_flags::sndmore);
  zap_.send(zmq::buffer(user), zmq::send_flags::sndmore);
  zap_.send(zmq::buffer(std::string()), zmq::send_flags::none);
}

// A monitor event: 2 bytes event, 4 bytes value, then the endpoint. A peer that does not speak
// CURVE at all never reaches ZAP: its handshake fails here.
void Gatekeeper::report_handshake() {
  zmq::message_t event, endpoint;
  if (!monitor_.recv(event, zmq::recv_flags::none)) return;
  if (event.more()) (void)monitor_.recv(endpoint, zmq::recv_flags::none);
  if (event.size() < 6) return;
  uint16_t id = 0;
  uint32_t value = 0;
  std::memcpy(&id, event.data(), 2);
  std::memcpy(&value, static_cast<const char*>(event.data()) + 2, 4);
  ++refused_;
  // Which failure a peer without CURVE causes depends on how far its greeting got.
  std::string why = "its handshake failed (it did not complete CURVE with this run's keys)";
  if (id == ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL && value == ZMQ_PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH)
    why = "it does not speak CURVE (no keys of this run)";
  else if (id == ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL)
    why = "it broke the CURVE handshake (protocol error " + std::to_string(value) + ")";
  log_.warn("refused a connection on " + endpoint.to_string() + ": " + why);
}

}  // namespace asperity::coupling
