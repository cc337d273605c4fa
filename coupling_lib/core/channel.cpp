#include "coupling_lib/core/channel.hpp"

#include <unistd.h>

#include <chrono>
#include <thread>

#include "base/text.hpp"
#include "coupling_lib/core/codec.hpp"
#include "coupling_lib/core/errors.hpp"

namespace asperity::coupling {

using Clock = std::chrono::steady_clock;

Channel::Channel(std::string self, ChannelOptions options, std::unique_ptr<Transport> transport,
                 std::unique_ptr<Discovery> discovery)
    : self_(std::move(self)),
      options_(std::move(options)),
      transport_(std::move(transport)),
      discovery_(std::move(discovery)),
      log_("coupling:" + self_) {}

Channel::~Channel() {
  if (!closed_) close(true, "participant '" + self_ + "' stopped without finalize()");
}

void Channel::announce() {
  discovery_->announce({self_, transport_->endpoint(), this_host(), transport_->network_endpoint(), (long long)getpid()});
  if (!transport_->network_endpoint().empty())
    log_.info("listening on " + transport_->network_endpoint() + " (CURVE) and " + transport_->endpoint());
}

namespace {
// Peers on this host over loopback, others over the network socket they announced.
std::string endpoint_for(const PeerInfo& peer, const std::string& self) {
  if (peer.host == this_host()) return peer.endpoint;
  if (peer.network_endpoint.empty())
    throw CouplingError("participant '" + peer.name + "' runs on host '" + peer.host +
                        "' and listens on loopback only, so '" + self + "' on host '" + this_host() +
                        "' cannot reach it: give both hosts addresses in the hosts file, or place them on one host");
  return peer.network_endpoint;
}
}  // namespace

std::optional<PeerInfo> believable_announcement(const std::vector<PeerInfo>& seen,
                                                const std::optional<std::pair<std::string, std::string>>& placed,
                                                std::vector<std::string>* ignored) {
  for (const PeerInfo& p : seen) {
    if (!placed) return p;
    const auto& [host, address] = *placed;
    const std::string prefix = "tcp://" + (address.find(':') == std::string::npos ? address : "[" + address + "]") + ":";
    const bool from_its_host = p.host == host;
    const bool at_its_address = p.network_endpoint.rfind(prefix, 0) == 0;
    if (from_its_host && (at_its_address || host == this_host())) return p;
    if (ignored)
      ignored->push_back("an announcement of '" + p.name + "' from host '" + p.host + "' at " +
                         (p.network_endpoint.empty() ? p.endpoint : p.network_endpoint) + ": the run placed it on '" +
                         host + "' (" + address + ")");
  }
  return std::nullopt;
}

void Channel::connect(const std::vector<std::string>& peers) {
  auto t0 = Clock::now();
  peers_.insert(peers.begin(), peers.end());  // accept their messages from now on
  for (const auto& p : peers) {
    for (;;) {
      std::optional<std::pair<std::string, std::string>> placed;
      if (auto it = options_.placement.find(p); it != options_.placement.end()) placed = it->second;
      std::vector<std::string> ignored;
      auto info = believable_announcement(discovery_->find_all(p), placed, &ignored);
      for (const std::string& i : ignored)
        if (ignored_.insert(i).second) log_.warn("ignored " + i + " (forged?)");
      if (info) {
        const std::string endpoint = endpoint_for(*info, self_);
        transport_->connect(p, endpoint);
        info_[p] = *info;
        peers_.insert(p);
        log_.debug("connected to " + p + " at " + endpoint);
        break;
      }
      double waited = std::chrono::duration<double>(Clock::now() - t0).count();
      if (waited > options_.discovery_timeout_s)
        throw PeerLostError(p, "participant '" + p + "' did not appear within " +
                                   std::to_string(int(options_.discovery_timeout_s)) + " s (run '" + options_.run_id +
                                   "'): is it running, with the same run id and DDS configuration?");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
}

void Channel::send(const std::string& peer, wire::Envelope& m) {
  m.set_sender(self_);
  m.set_run_id(options_.run_id);
  std::string bytes = encode(m);
  bytes_sent_ += bytes.size();
  transport_->send(peer, bytes);
}

bool Channel::poll_once(int timeout_ms) {
  std::string sender, bytes;
  if (!transport_->receive(sender, bytes, timeout_ms)) return false;
  if (!peers_.count(sender)) {
    log_.warn("ignored a message from '" + sender + "', which is not a peer of this run");
    return true;
  }
  queues_[sender].push_back(decode(bytes, sender, options_.run_id, options_.max_message_bytes));
  return true;
}

wire::Envelope Channel::receive(const std::string& peer, const std::string& waiting_for) {
  auto last_heard = Clock::now();
  for (;;) {
    auto& q = queues_[peer];
    if (!q.empty()) {
      wire::Envelope m = std::move(q.front());
      q.pop_front();
      if (m.has_goodbye())
        throw PeerLostError(
            peer, m.goodbye().error()
                      ? "participant '" + peer + "' stopped with an error: " + m.goodbye().reason()
                      : "participant '" + peer + "' finished while '" + self_ + "' waited for " + waiting_for);
      return m;
    }
    if (poll_once(100)) {
      last_heard = Clock::now();
      continue;
    }
    if (discovery_->state(peer) == PeerState::gone) {
      // Let a goodbye that is already on its way arrive first.
      while (poll_once(50)) {
      }
      if (!queues_[peer].empty()) continue;
      const PeerInfo& i = info_[peer];
      throw PeerLostError(peer, "lost participant '" + peer + "' (pid " + std::to_string(i.pid) + " on " + i.host +
                                    "): its process exited or crashed while '" + self_ + "' waited for " + waiting_for);
    }
    double silent = std::chrono::duration<double>(Clock::now() - last_heard).count();
    if (silent > options_.peer_timeout_s)
      throw PeerLostError(peer, "participant '" + peer + "' stopped answering: nothing for " +
                                    std::to_string(int(silent)) + " s while '" + self_ + "' waited for " + waiting_for +
                                    " (coupling.peer_timeout)");
  }
}

void Channel::close(bool error, const std::string& reason) {
  if (closed_) return;
  closed_ = true;
  for (const auto& p : peers_) {
    if (discovery_->state(p) == PeerState::gone) continue;  // a goodbye would only linger
    wire::Envelope m;
    m.mutable_goodbye()->set_error(error);
    m.mutable_goodbye()->set_reason(reason);
    try {
      send(p, m);
    } catch (const std::exception&) {
      // The peer may be gone already; nothing else to tell it.
    }
  }
  discovery_->withdraw();
}

}  // namespace asperity::coupling
