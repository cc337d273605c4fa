#include <dds/dds.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

#include "announcement.h"
#include "base/run_context.hpp"
#include "coupling_lib/core/discovery.hpp"
#include "coupling_lib/core/errors.hpp"

namespace asperity::coupling {

std::string this_host() {
  if (!RunContext::get().host_name.empty()) return RunContext::get().host_name;
  char buf[256] = {0};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

bool local_process_gone(long long pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return true;
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  auto close = text.rfind(')');
  if (close == std::string::npos || close + 2 >= text.size()) return false;
  char state = text[close + 2];
  return state == 'Z' || state == 'X';
}

namespace {

void check(dds_return_t rc, const char* what) {
  if (rc < 0)
    throw CouplingError(std::string("Cyclone DDS: ") + what + " failed (" + dds_strretcode(rc) +
                        "); check CYCLONEDDS_URI (the project default is config/cyclonedds.xml)");
}

class DdsDiscovery final : public Discovery {
 public:
  explicit DdsDiscovery(std::string run_id) : run_id_(std::move(run_id)), host_(this_host()) {
    dds_domainid_t domain = DDS_DOMAIN_DEFAULT;
    if (const auto d = RunContext::get().dds_domain) domain = dds_domainid_t(*d);
    participant_ = dds_create_participant(domain, nullptr, nullptr);
    check(participant_, "creating a participant");
    topic_ = dds_create_topic(participant_, &asperity_discovery_Announcement_desc, "asperity_announcement", nullptr,
                              nullptr);
    check(topic_, "creating the announcement topic");
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
    // A writer whose process stops renewing its lease for 2 s is reported not alive.
    dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(2));
    dds_qset_partition1(qos, ("asperity-" + run_id_).c_str());
    writer_ = dds_create_writer(participant_, topic_, qos, nullptr);
    // The reader keeps several samples per name: a second writer of the name (a stranger's
    // forgery) must not push the true announcement out.
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 16);
    reader_ = dds_create_reader(participant_, topic_, qos, nullptr);
    dds_delete_qos(qos);
    check(writer_, "creating the announcement writer");
    check(reader_, "creating the announcement reader");
  }
  ~DdsDiscovery() override { dds_delete(participant_); }

  void announce(const PeerInfo& self) override {
    std::string run = run_id_;
    asperity_discovery_Announcement a{};
    a.run_id = run.data();
    a.name = const_cast<char*>(self.name.c_str());
    a.endpoint = const_cast<char*>(self.endpoint.c_str());
    a.network_endpoint = const_cast<char*>(self.network_endpoint.c_str());
    a.host = const_cast<char*>(self.host.c_str());
    a.pid = self.pid;
    check(dds_write(writer_, &a), "announcing this participant");
    announced_ = true;
  }

  void withdraw() override {
    if (!announced_) return;
    announced_ = false;
    // Deleting the writer unregisters its instance: readers see it not alive at once.
    dds_delete(writer_);
  }

  std::optional<PeerInfo> find(const std::string& name) override {
    refresh();
    auto it = peers_.find(name);
    if (it == peers_.end() || !it->second.alive) return std::nullopt;
    return it->second.info;
  }

  std::vector<PeerInfo> find_all(const std::string& name) override {
    refresh();
    auto it = peers_.find(name);
    if (it == peers_.end() || !it->second.alive) return {};
    return it->second.seen;
  }

  PeerState state(const std::string& name) override {
    refresh();
    auto it = peers_.find(name);
    if (it == peers_.end()) return PeerState::unknown;
    if (!it->second.alive) return PeerState::gone;
    if (it->second.info.host == host_ && local_process_gone(it->second.info.pid)) return PeerState::gone;
    return PeerState::alive;
  }

 private:
  struct Entry {
    PeerInfo info;               // the latest
    std::vector<PeerInfo> seen;  // every distinct one, the latest first
    bool alive = false;
  };
  void refresh() {
    constexpr int kMax = 64;
    void* samples[kMax] = {nullptr};
    dds_sample_info_t infos[kMax];
    dds_return_t n = dds_read(reader_, samples, infos, kMax, kMax);
    check(n, "reading announcements");
    for (int i = 0; i < n; ++i) {
      if (infos[i].valid_data) {
        auto* a = static_cast<asperity_discovery_Announcement*>(samples[i]);
        if (run_id_ != a->run_id) continue;
        Entry& e = peers_[a->name];
        e.info = {a->name, a->endpoint, a->host, a->network_endpoint, a->pid};
        auto same = [&](const PeerInfo& p) {
          return p.endpoint == e.info.endpoint && p.network_endpoint == e.info.network_endpoint && p.host == e.info.host;
        };
        e.seen.erase(std::remove_if(e.seen.begin(), e.seen.end(), same), e.seen.end());
        e.seen.insert(e.seen.begin(), e.info);
        handle_name_[infos[i].instance_handle] = a->name;
      }
      auto h = handle_name_.find(infos[i].instance_handle);
      if (h != handle_name_.end()) peers_[h->second].alive = infos[i].instance_state == DDS_IST_ALIVE;
    }
    if (n > 0) dds_return_loan(reader_, samples, n);
  }

  std::string run_id_, host_;
  dds_entity_t participant_ = 0, topic_ = 0, writer_ = 0, reader_ = 0;
  bool announced_ = false;
  std::map<std::string, Entry> peers_;
  std::map<dds_instance_handle_t, std::string> handle_name_;
};

// Process-wide registry for in-process tests.
struct Registry {
  std::mutex m;
  std::map<std::string, std::map<std::string, PeerInfo>> runs;
  std::map<std::string, std::map<std::string, bool>> withdrawn;
};
Registry& registry() {
  static Registry r;
  return r;
}

class InprocDiscovery final : public Discovery {
 public:
  explicit InprocDiscovery(std::string run_id) : run_id_(std::move(run_id)) {}
  void announce(const PeerInfo& self) override {
    std::lock_guard<std::mutex> lock(registry().m);
    registry().runs[run_id_][self.name] = self;
    registry().withdrawn[run_id_][self.name] = false;
    name_ = self.name;
  }
  void withdraw() override {
    std::lock_guard<std::mutex> lock(registry().m);
    if (!name_.empty()) registry().withdrawn[run_id_][name_] = true;
  }
  std::optional<PeerInfo> find(const std::string& name) override {
    std::lock_guard<std::mutex> lock(registry().m);
    auto& run = registry().runs[run_id_];
    auto it = run.find(name);
    if (it == run.end() || registry().withdrawn[run_id_][name]) return std::nullopt;
    return it->second;
  }
  PeerState state(const std::string& name) override {
    std::lock_guard<std::mutex> lock(registry().m);
    auto& run = registry().runs[run_id_];
    if (!run.count(name)) return PeerState::unknown;
    return registry().withdrawn[run_id_][name] ? PeerState::gone : PeerState::alive;
  }

 private:
  std::string run_id_, name_;
};

}  // namespace

std::unique_ptr<Discovery> make_dds_discovery(const std::string& run_id) {
  return std::make_unique<DdsDiscovery>(run_id);
}
std::unique_ptr<Discovery> make_inproc_discovery(const std::string& run_id) {
  return std::make_unique<InprocDiscovery>(run_id);
}

}  // namespace asperity::coupling
