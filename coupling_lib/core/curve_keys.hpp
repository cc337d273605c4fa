#pragma once
// The CURVE keys of one run (ZeroMQ's elliptic-curve authentication and encryption): every
// participant has its own key pair and knows the public keys of its peers. The orchestrator
// makes them for each run and hands each participant its file (readable only by the user);
// they never travel over DDS, so a forged announcement cannot make a participant trust a
// stranger: the peer's key is checked first.
#include <map>
#include <string>

namespace asperity::coupling {

struct CurveKeyPair {
  std::string public_key, secret_key;  // Z85 text, 40 characters each
};

struct RunKeys {
  std::string self;                          // this participant's name
  CurveKeyPair own;                          // its key pair
  std::map<std::string, std::string> peers;  // peer name -> its public key
  // peer name -> the host it was placed on and that host's address: an announcement of the peer
  // from anywhere else is not believed (a stranger's forgery cannot redirect this participant).
  std::map<std::string, std::pair<std::string, std::string>> placement;

  bool empty() const { return own.public_key.empty(); }
  // Reads a keys file; throws CouplingError naming the file and line when it is malformed or
  // readable by others than its owner.
  static RunKeys load(const std::string& path);
  // The file's text (write it with mode 0600).
  std::string text() const;
};

CurveKeyPair make_curve_key_pair();

}  // namespace asperity::coupling
