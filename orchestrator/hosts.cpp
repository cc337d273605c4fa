#include "orchestrator/hosts.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>

#include "base/text.hpp"
#include "config/hosts_schema.hpp"
#include "orchestrator/remote.hpp"

namespace asperity::orchestrator {

const Host* Hosts::find(const std::string& name) const {
  for (const Host& h : hosts)
    if (h.name == name) return &h;
  return nullptr;
}

std::vector<std::string> local_addresses() {
  std::vector<std::string> out;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return out;
  for (ifaddrs* a = list; a; a = a->ifa_next) {
    if (!a->ifa_addr) continue;
    char buf[INET6_ADDRSTRLEN] = {0};
    if (a->ifa_addr->sa_family == AF_INET)
      inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(a->ifa_addr)->sin_addr, buf, sizeof buf);
    else if (a->ifa_addr->sa_family == AF_INET6)
      inet_ntop(AF_INET6, &reinterpret_cast<sockaddr_in6*>(a->ifa_addr)->sin6_addr, buf, sizeof buf);
    else continue;
    out.push_back(buf);
  }
  freeifaddrs(list);
  return out;
}

namespace {

// "" if `a` is an address a participant may bind to, else why not.
std::string address_problem(const std::string& a) {
  in_addr v4{};
  in6_addr v6{};
  if (inet_pton(AF_INET, a.c_str(), &v4) == 1) {
    if (v4.s_addr == 0) return "0.0.0.0 would listen on every network; give the host's address on the run's network";
    return "";
  }
  if (inet_pton(AF_INET6, a.c_str(), &v6) == 1) {
    if (IN6_IS_ADDR_UNSPECIFIED(&v6)) return ":: would listen on every network; give the host's address";
    return "";
  }
  return "'" + a + "' is not an IP address (participants bind to it, so a name would have to be resolved first; "
         "write the address itself)";
}

bool is_loopback(const std::string& a) { return a.rfind("127.", 0) == 0 || a == "::1"; }

// A path of the hosts file: ~/ is the user's home (as ssh users write keys), else relative to the file.
std::string login_path(const cfg::CaseFile& file, const std::string& p) {
  const char* home = std::getenv("HOME");
  if (p.rfind("~/", 0) == 0 && home) return std::string(home) + p.substr(1);
  return file.resolve_path(p);
}

Hosts read_hosts(const cfg::CaseFile& file, const YAML::Node& section) {
  Hosts hs;
  hs.launcher = section["launcher"].as<std::string>();
  std::map<std::string, YAML::Node> by_address, by_name;
  for (const YAML::Node& n : section["hosts"]) {
    Host h;
    h.name = n["name"].as<std::string>();
    h.address = n["address"].as<std::string>();
    h.shared_fs = n["shared_fs"].as<bool>();
    h.origin = file.path() + ":" + std::to_string(n["address"].Mark().line + 1);
    if (n["workdir"]) h.workdir = n["workdir"].as<std::string>();
    if (n["bin_dir"]) h.bin_dir = n["bin_dir"].as<std::string>();
    if (n["mpi_host"]) h.mpi_host = n["mpi_host"].as<std::string>();
    if (const YAML::Node s = n["ssh"]) {
      SshLogin l;
      if (s["host"]) l.host = s["host"].as<std::string>();
      if (s["user"]) l.user = s["user"].as<std::string>();
      if (s["key"]) l.key = login_path(file, s["key"].as<std::string>());
      if (s["known_hosts"]) l.known_hosts = login_path(file, s["known_hosts"].as<std::string>());
      auto must_exist = [&](const char* key, const std::string& path) {
        if (s[key] && !std::filesystem::exists(path))
          file.fail(s[key], std::string("ssh ") + key + " '" + path + "' of host '" + h.name + "' does not exist",
                    "give the path of the file (~/ is your home; other relative paths start at this file's folder)");
      };
      must_exist("key", l.key);
      must_exist("known_hosts", l.known_hosts);
      l.port = s["port"].as<int>();
      for (const YAML::Node& o : s["options"]) l.options.push_back(o.as<std::string>());
      h.ssh = l;
    }
    if (by_name.count(h.name))
      file.fail(n["name"], "two hosts are named '" + h.name + "'", "give each host its own name");
    if (const std::string why = address_problem(h.address); !why.empty()) file.fail(n["address"], why);
    if (by_address.count(h.address))
      file.fail(n["address"],
                "hosts '" + by_address[h.address]["name"].as<std::string>() + "' and '" + h.name + "' have one address, " +
                    h.address,
                "each host needs its own address (participants of one machine go on one host)");
    if (!h.shared_fs && (h.workdir.empty() || h.workdir[0] != '/'))
      file.fail(n, "host '" + h.name + "' does not share the file system, so it needs an absolute `workdir`",
                "add workdir: /scratch/you/asperity (its participants write there; the results are gathered)");
    if (hs.launcher == "ssh" && !h.ssh) h.ssh = SshLogin{};
    by_name[h.name] = n;
    by_address[h.address] = n;
    hs.hosts.push_back(h);
  }
  return hs;
}

}  // namespace

Placement place(const cfg::CaseFile& c, const Plan& plan, const std::string& hosts_file) {
  Placement p;
  std::unique_ptr<cfg::CaseFile> file;
  YAML::Node section;
  bool have_hosts = false;  // (a default YAML::Node is a defined null, not false)
  if (!hosts_file.empty()) {
    file = std::make_unique<cfg::CaseFile>(cfg::CaseFile::load(hosts_file, {}, cfg::hosts_file_schema()));
    section = file->root();
    have_hosts = true;
  } else if (c.root()["hosts"]) {
    section = c.root()["hosts"];
    have_hosts = true;
  }
  const YAML::Node programs = c.root()["participants"];
  if (!have_hosts) {  // everyone here, on loopback
    for (const auto& q : plan.participants) {
      if (programs[q.name] && programs[q.name]["host"])
        c.fail(programs[q.name]["host"], "participant '" + q.name + "' names a host, but the run has no hosts",
               "give a hosts file (orchestrator run --hosts FILE) or a `hosts:` section (docs/hosts.md)");
      p.host_of[q.name] = "";
    }
    return p;
  }
  const cfg::CaseFile& where = file ? *file : c;
  p.hosts = read_hosts(where, section);
  const std::vector<std::string> mine = local_addresses();
  for (const Host& h : p.hosts.hosts)
    if (std::find(mine.begin(), mine.end(), h.address) != mine.end()) p.local_host = h.name;
  std::vector<std::string> names;
  for (const Host& h : p.hosts.hosts) names.push_back(h.name);
  for (const auto& q : plan.participants) {
    std::string host = p.local_host;
    if (programs[q.name] && programs[q.name]["host"]) {
      host = programs[q.name]["host"].as<std::string>();
      if (!p.hosts.find(host))
        c.fail(programs[q.name]["host"], "participant '" + q.name + "' is placed on host '" + host +
                                             "', which the hosts do not list" + did_you_mean(host, names));
    }
    if (host.empty() && p.hosts.launcher != "local") {
      std::string have;
      for (const std::string& a : mine) have += (have.empty() ? "" : ", ") + a;
      where.fail(section["hosts"],
                 "participant '" + q.name + "' names no host, and none of the hosts' addresses is this machine's (" +
                     have + "), so the orchestrator's host is not among them",
                 "add this machine with the address the other hosts reach it at, or place '" + q.name + "' with host:");
    }
    p.host_of[q.name] = host;
  }
  if (p.hosts.launcher == "local") return p;  // placed in name only: everyone here, on loopback
  std::map<std::string, int> used;
  for (const auto& [q, h] : p.host_of) ++used[h];
  p.distributed = used.size() > 1 || (used.size() == 1 && used.begin()->first != p.local_host);
  if (p.distributed)
    for (const auto& [h, n] : used)
      if (is_loopback(p.hosts.find(h)->address))
        where.fail(section["hosts"], "host '" + h + "' has the loopback address " + p.hosts.find(h)->address +
                                         ", which the other hosts of this run cannot reach");
  return p;
}

void check_hosts_reachable(const Placement& p) {
  if (!p.distributed) return;
  std::set<std::string> used;
  for (const auto& [q, h] : p.host_of) used.insert(h);
  for (const std::string& name : used) {
    if (name == p.local_host || name.empty()) continue;
    const Host& h = *p.hosts.find(name);
    if (p.hosts.launcher != "ssh" && !h.ssh) continue;  // mpirun without ssh details: mpirun checks
    const std::vector<std::string> have = remote_addresses(h);
    if (std::find(have.begin(), have.end(), h.address) == have.end()) {
      std::string list;
      for (const std::string& a : have)
        if (address_problem(a).empty() && a.find(':') == std::string::npos) list += (list.empty() ? "" : ", ") + a;
      throw UserError(h.origin + ": error: " + h.address + " is not an address of host '" + h.name +
                      "' (it has " + list + ")\n  hint: give the address it has on the network the hosts share");
    }
  }
}

}  // namespace asperity::orchestrator
