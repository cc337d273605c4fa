#include "coupling_lib/core/curve_keys.hpp"

#include <sys/stat.h>
#include <zmq.h>

#include <fstream>
#include <sstream>

#include "coupling_lib/core/errors.hpp"

namespace asperity::coupling {

CurveKeyPair make_curve_key_pair() {
  char pub[41] = {0}, sec[41] = {0};
  if (zmq_curve_keypair(pub, sec) != 0)
    throw CouplingError(std::string("cannot make a CURVE key pair: ") + zmq_strerror(zmq_errno()) +
                        " (this libzmq lacks CURVE support)");
  return {pub, sec};
}

RunKeys RunKeys::load(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) throw CouplingError("the run's keys file " + path + " does not exist");
  if (st.st_mode & (S_IRWXG | S_IRWXO))
    throw CouplingError("the run's keys file " + path + " is readable by others than its owner (mode " +
                        [&] {
                          std::ostringstream o;
                          o << std::oct << (st.st_mode & 0777);
                          return o.str();
                        }() +
                        "); it must be 0600");
  std::ifstream in(path);
  RunKeys k;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string kind, name, pub, sec, address;
    ls >> kind >> name >> pub >> sec >> address;
    auto bad = [&](const std::string& what) {
      return CouplingError(path + ":" + std::to_string(line_no) + ": " + what);
    };
    if (pub.size() != 40) throw bad("expected a 40-character Z85 public key");
    if (kind == "self") {
      if (sec.size() != 40) throw bad("expected the 40-character Z85 secret key after the public key");
      k.self = name;
      k.own = {pub, sec};
    } else if (kind == "peer") {
      k.peers[name] = pub;
      if (!sec.empty()) {  // its host and address
        if (address.empty()) throw bad("expected 'peer NAME PUBLIC [HOST ADDRESS]'");
        k.placement[name] = {sec, address};
      }
    } else {
      throw bad("unknown entry '" + kind + "' (expected 'self NAME PUBLIC SECRET' or 'peer NAME PUBLIC')");
    }
  }
  if (k.empty()) throw CouplingError(path + ": no 'self' line: the file holds no key pair of this participant");
  return k;
}

std::string RunKeys::text() const {
  std::string t = "# CURVE keys of one asperity run (made by the orchestrator; keep it mode 0600)\n";
  t += "self " + self + " " + own.public_key + " " + own.secret_key + "\n";
  for (const auto& [name, pub] : peers) {
    t += "peer " + name + " " + pub;
    if (auto p = placement.find(name); p != placement.end()) t += " " + p->second.first + " " + p->second.second;
    t += "\n";
  }
  return t;
}

}  // namespace asperity::coupling
