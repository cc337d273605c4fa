// A stranger on the run's network: connects to a participant's CURVE endpoint and sends
// well-formed coupling messages (a hello and a data message that claim to come from a real
// participant, with the run's id), once without CURVE and once with a key pair of its own and the
// participant's true public key (public keys are not secret). Prints what it sent and whether
// anything came back; the participant must refuse both (tests/hosts/check_rogue.py).
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <zmq.hpp>

#include "coupling_lib/core/codec.hpp"
#include "coupling_lib/core/curve_keys.hpp"

using namespace asperity::coupling;

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: rogue_peer ENDPOINT SERVER_PUBLIC_KEY RUN_ID CLAIMED_NAME SECONDS\n");
    return 2;
  }
  const std::string endpoint = argv[1], server_key = argv[2], run_id = argv[3], claimed = argv[4];
  const double seconds = std::stod(argv[5]);
  zmq::context_t ctx(1);
  zmq::socket_t plain(ctx, zmq::socket_type::dealer), curve(ctx, zmq::socket_type::dealer);
  for (zmq::socket_t* s : {&plain, &curve}) {
    s->set(zmq::sockopt::routing_id, claimed);
    s->set(zmq::sockopt::linger, 0);
  }
  const CurveKeyPair mine = make_curve_key_pair();
  curve.set(zmq::sockopt::curve_serverkey, server_key);
  curve.set(zmq::sockopt::curve_publickey, mine.public_key);
  curve.set(zmq::sockopt::curve_secretkey, mine.secret_key);
  plain.connect(endpoint);
  curve.connect(endpoint);
  asperity::wire::Envelope hello, data;
  for (asperity::wire::Envelope* m : {&hello, &data}) m->set_sender(claimed), m->set_run_id(run_id);
  hello.mutable_hello()->set_pid(1);
  hello.mutable_hello()->set_host("rogue");
  const std::string a = encode(hello), b = encode(data);
  int sent = 0, answers = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    for (zmq::socket_t* s : {&plain, &curve}) {
      for (const std::string* m : {&a, &b})
        if (s->send(zmq::buffer(*m), zmq::send_flags::dontwait)) ++sent;
      zmq::message_t reply;
      if (s->recv(reply, zmq::recv_flags::dontwait)) ++answers;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  std::printf("rogue_peer: queued %d messages to %s, got %d answers\n", sent, endpoint.c_str(), answers);
  return 0;
}
