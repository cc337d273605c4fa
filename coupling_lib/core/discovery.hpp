#pragma once
// How participants find each other's endpoints and learn that a peer is gone. Real runs use a
// Cyclone DDS topic (announcement with name, endpoint, pid, host; liveliness with a short
// lease); in-process tests use a registry.
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace asperity::coupling {

struct PeerInfo {
  std::string name, endpoint, host;
  std::string network_endpoint;  // "" when it listens on loopback only
  long long pid = 0;
};

enum class PeerState { unknown, alive, gone };

class Discovery {
 public:
  virtual ~Discovery() = default;
  virtual void announce(const PeerInfo& self) = 0;
  virtual std::optional<PeerInfo> find(const std::string& name) = 0;  // alive peers only
  // Every distinct announcement made under the name while it is alive, the latest first: a
  // stranger may announce a name too, and the caller decides which to believe.
  virtual std::vector<PeerInfo> find_all(const std::string& name) {
    auto one = find(name);
    return one ? std::vector<PeerInfo>{*one} : std::vector<PeerInfo>{};
  }
  virtual PeerState state(const std::string& name) = 0;
  virtual void withdraw() = 0;
};

// DDS on the configuration of CYCLONEDDS_URI (the project's default is loopback only); the run
// id keeps concurrent runs apart (a DDS partition and a key field).
std::unique_ptr<Discovery> make_dds_discovery(const std::string& run_id);
std::unique_ptr<Discovery> make_inproc_discovery(const std::string& run_id);

// True if a process of this host with this pid no longer runs (or is a zombie).
bool local_process_gone(long long pid);
// The host's name in the run: the hosts file's (ASPERITY_HOST, set by the orchestrator; hosts
// may share a system host name, e.g. containers), else the system's.
std::string this_host();

}  // namespace asperity::coupling
