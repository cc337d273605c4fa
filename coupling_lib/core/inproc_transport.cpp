#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>

#include "coupling_lib/core/errors.hpp"
#include "coupling_lib/core/transport.hpp"

namespace asperity::coupling {
namespace {

struct Mailbox {
  std::mutex m;
  std::condition_variable cv;
  std::deque<std::pair<std::string, std::string>> queue;
};

struct Hub {
  std::mutex m;
  std::map<std::string, std::shared_ptr<Mailbox>> boxes;
  std::shared_ptr<Mailbox> box(const std::string& name) {
    std::lock_guard<std::mutex> lock(m);
    auto& b = boxes[name];
    if (!b) b = std::make_shared<Mailbox>();
    return b;
  }
};
Hub& hub() {
  static Hub h;
  return h;
}

class InprocTransport final : public Transport {
 public:
  InprocTransport(const std::string& name, const std::string& scope)
      : name_(name), scope_(scope), own_(hub().box(scope + "/" + name)) {}
  std::string endpoint() const override { return "inproc://" + name_; }
  void connect(const std::string& peer, const std::string&) override { peers_[peer] = hub().box(scope_ + "/" + peer); }
  void send(const std::string& peer, const std::string& bytes) override {
    auto it = peers_.find(peer);
    if (it == peers_.end()) throw CouplingError("no connection to participant '" + peer + "'");
    {
      std::lock_guard<std::mutex> lock(it->second->m);
      it->second->queue.emplace_back(name_, bytes);
    }
    it->second->cv.notify_one();
  }
  bool receive(std::string& sender, std::string& bytes, int timeout_ms) override {
    std::unique_lock<std::mutex> lock(own_->m);
    if (!own_->cv.wait_for(lock, std::chrono::milliseconds(timeout_ms), [&] { return !own_->queue.empty(); }))
      return false;
    sender = std::move(own_->queue.front().first);
    bytes = std::move(own_->queue.front().second);
    own_->queue.pop_front();
    return true;
  }

 private:
  std::string name_, scope_;
  std::shared_ptr<Mailbox> own_;
  std::map<std::string, std::shared_ptr<Mailbox>> peers_;
};

}  // namespace

std::unique_ptr<Transport> make_inproc_transport(const std::string& name, const std::string& scope) {
  return std::make_unique<InprocTransport>(name, scope);
}

}  // namespace asperity::coupling
