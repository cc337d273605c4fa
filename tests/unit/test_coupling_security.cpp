// The coupling's defences off loopback: CURVE between participants that hold the run's keys, a
// stranger's connection refused, the keys file checked, and an announcement believed only from
// the host the run placed the peer on. 127.0.0.2 stands in for a network address (the transport
// speaks plain TCP only to 127.0.0.1).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "coupling_lib/core/channel.hpp"
#include "coupling_lib/core/curve_keys.hpp"
#include "coupling_lib/core/discovery.hpp"
#include "coupling_lib/core/errors.hpp"
#include "coupling_lib/core/transport.hpp"
#include "temp_path.hpp"

using namespace asperity::coupling;

namespace {

struct Pair {
  RunKeys a, b;
  Pair() {
    a.self = "a", b.self = "b";
    a.own = make_curve_key_pair(), b.own = make_curve_key_pair();
    a.peers["b"] = b.own.public_key, b.peers["a"] = a.own.public_key;
  }
};

std::unique_ptr<Transport> secured(const std::string& name, const RunKeys& keys) {
  ZmqTransportOptions o;
  o.name = name;
  o.network_address = "127.0.0.2";
  o.keys = keys;
  return make_zmq_transport(o);
}

bool receive_within(Transport& t, std::string& sender, std::string& bytes, int ms) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < until)
    if (t.receive(sender, bytes, 50)) return true;
  return false;
}

}  // namespace

TEST(CouplingSecurity, ParticipantsWithTheRunsKeysTalkOverCurve) {
  Pair k;
  auto a = secured("a", k.a), b = secured("b", k.b);
  ASSERT_EQ(b->network_endpoint().rfind("tcp://127.0.0.2:", 0), 0u);
  a->connect("b", b->network_endpoint());
  a->send("b", "hello over CURVE");
  std::string sender, bytes;
  ASSERT_TRUE(receive_within(*b, sender, bytes, 3000));
  EXPECT_EQ(sender, "a");  // the door named it by its key, and it calls itself a
  EXPECT_EQ(bytes, "hello over CURVE");
}

TEST(CouplingSecurity, AStrangersKeyIsRefusedAndItsMessagesNeverArrive) {
  Pair k;
  auto b = secured("b", k.b);
  RunKeys stranger;
  stranger.self = "a";  // it even claims a participant's name
  stranger.own = make_curve_key_pair();
  stranger.peers["b"] = k.b.own.public_key;  // and knows b's public key
  auto s = secured("a", stranger);
  s->connect("b", b->network_endpoint());
  s->send("b", "let me in");
  std::string sender, bytes;
  EXPECT_FALSE(receive_within(*b, sender, bytes, 1000));
}

TEST(CouplingSecurity, NoPlainConnectionOffLoopback) {
  Pair k;
  auto b = secured("b", k.b);
  auto plain = make_zmq_transport("a");  // no keys at all
  EXPECT_THROW(plain->connect("b", b->network_endpoint()), CouplingError);
  ZmqTransportOptions o;
  o.name = "c";
  o.network_address = "127.0.0.2";
  EXPECT_THROW(make_zmq_transport(o), CouplingError);  // a network socket needs keys
}

TEST(CouplingSecurity, KeysFileRoundTripsAndMustBePrivate) {
  Pair k;
  k.a.placement["b"] = {"h2", "198.51.100.3"};
  const std::string path = test_temp_path("keys");
  {
    std::ofstream(path) << k.a.text();
  }
  chmod(path.c_str(), 0644);
  try {
    RunKeys::load(path);
    FAIL() << "a keys file readable by others was accepted";
  } catch (const CouplingError& e) {
    EXPECT_NE(std::string(e.what()).find("mode 644"), std::string::npos) << e.what();
  }
  chmod(path.c_str(), 0600);
  const RunKeys back = RunKeys::load(path);
  EXPECT_EQ(back.self, "a");
  EXPECT_EQ(back.own.secret_key, k.a.own.secret_key);
  EXPECT_EQ(back.peers.at("b"), k.b.own.public_key);
  EXPECT_EQ(back.placement.at("b"), std::make_pair(std::string("h2"), std::string("198.51.100.3")));
  {
    std::ofstream(path) << "self a short\n";
  }
  try {
    RunKeys::load(path);
    FAIL() << "a malformed keys file was accepted";
  } catch (const CouplingError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":1:"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(CouplingSecurity, OnlyTheAnnouncementFromThePlacedHostIsBelieved) {
  const PeerInfo real{"solid", "tcp://127.0.0.1:5000", "h2", "tcp://198.51.100.3:5001", 42};
  const PeerInfo elsewhere{"solid", "tcp://127.0.0.1:6000", "h3", "tcp://198.51.100.4:6001", 7};
  const PeerInfo lying{"solid", "tcp://127.0.0.1:6000", "h2", "tcp://198.51.100.4:6001", 7};  // right name of host
  const std::pair<std::string, std::string> placed{"h2", "198.51.100.3"};
  std::vector<std::string> ignored;
  auto got = believable_announcement({elsewhere, lying, real}, placed, &ignored);  // the forgeries are newer
  ASSERT_TRUE(got);
  EXPECT_EQ(got->network_endpoint, real.network_endpoint);
  EXPECT_EQ(ignored.size(), 2u);
  EXPECT_FALSE(believable_announcement({elsewhere, lying}, placed));
  // Without a placement (one host, loopback) the latest announcement is taken.
  EXPECT_EQ(believable_announcement({elsewhere, real}, std::nullopt)->host, "h3");
}

// A second writer of a name (a forgery) must not push the true announcement out of the reader.
TEST(CouplingSecurity, DiscoveryKeepsEveryAnnouncementOfAName) {
  setenv("CYCLONEDDS_URI", "file://" ASPERITY_SOURCE_DIR "/config/cyclonedds.xml", 1);  // loopback only
  const std::string run = "security-" + std::to_string(getpid());
  auto real = make_dds_discovery(run), forger = make_dds_discovery(run), reader = make_dds_discovery(run);
  real->announce({"solid", "tcp://127.0.0.1:5000", "h2", "tcp://198.51.100.3:5001", 42});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  forger->announce({"solid", "tcp://127.0.0.1:6000", "h3", "tcp://198.51.100.4:6001", 7});
  std::vector<PeerInfo> seen;
  for (int i = 0; i < 100 && seen.size() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    seen = reader->find_all("solid");
  }
  ASSERT_EQ(seen.size(), 2u);
  auto believed = believable_announcement(seen, std::make_pair(std::string("h2"), std::string("198.51.100.3")));
  ASSERT_TRUE(believed);
  EXPECT_EQ(believed->pid, 42);
}
