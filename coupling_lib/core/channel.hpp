#pragma once
// Messages to and from named peers over a Transport, found through a Discovery, with checked
// decoding and with the liveness of the awaited peer watched while waiting: a peer that is gone,
// says goodbye with an error, or stays silent too long ends the wait with a PeerLostError.
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "base/log.hpp"
#include "coupling.pb.h"
#include "coupling_lib/core/discovery.hpp"
#include "coupling_lib/core/transport.hpp"

namespace asperity::coupling {

struct ChannelOptions {
  std::string run_id;
  double peer_timeout_s = 600;      // silence while awaited
  double discovery_timeout_s = 60;  // peers must appear within this
  std::size_t max_message_bytes = std::size_t(1) << 30;
  // peer -> (host, address) the run placed it on (from the run's keys file); empty: believe any
  // announcement (one host, loopback).
  std::map<std::string, std::pair<std::string, std::string>> placement;
};

// The announcement to believe among those made under a peer's name: the latest one from the
// host the run placed the peer on, listening on that host's address. The others go to `ignored`
// (described). nullopt if none qualifies.
std::optional<PeerInfo> believable_announcement(const std::vector<PeerInfo>& seen,
                                                const std::optional<std::pair<std::string, std::string>>& placed,
                                                std::vector<std::string>* ignored = nullptr);

class Channel {
 public:
  Channel(std::string self, ChannelOptions options, std::unique_ptr<Transport> transport,
          std::unique_ptr<Discovery> discovery);
  ~Channel();

  const std::string& self() const { return self_; }
  void announce();
  // Waits until every peer is announced, then connects to it.
  void connect(const std::vector<std::string>& peers);
  void send(const std::string& peer, wire::Envelope& message);
  // The next message from `peer`; messages from other peers wait in a queue. `waiting_for`
  // describes the wait for error messages ("the forces of window 3").
  wire::Envelope receive(const std::string& peer, const std::string& waiting_for);
  // Says goodbye to every connected peer and withdraws the announcement.
  void close(bool error, const std::string& reason);
  std::size_t bytes_sent() const { return bytes_sent_; }

 private:
  bool poll_once(int timeout_ms);  // moves one message into the queues
  std::string self_;
  ChannelOptions options_;
  std::unique_ptr<Transport> transport_;
  std::unique_ptr<Discovery> discovery_;
  std::set<std::string> peers_;
  std::map<std::string, PeerInfo> info_;
  std::set<std::string> ignored_;  // announcements not believed, logged once
  std::map<std::string, std::deque<wire::Envelope>> queues_;
  bool closed_ = false;
  std::size_t bytes_sent_ = 0;
  Logger log_;
};

}  // namespace asperity::coupling
