#include "config/hosts_schema.hpp"

namespace asperity::cfg {

namespace {

SchemaPtr host_list_schema() {
  auto ssh = object({optional("host", string(),
                              "where to log in, if not at `address` (e.g. a login name on a management "
                              "network; `validate` then checks that `address` is one of the host's)"),
                     optional("user", string(), "login name (default: the orchestrator's user)"),
                     with_default("port", range(integer(), 1, 65535), "22", "sshd's port"),
                     optional("key", string(), "private key file (ssh -i)"),
                     optional("known_hosts", string(), "known-hosts file holding the host's key (default: ssh's own)"),
                     with_default("options", list(string()), "[]", "more ssh -o options, e.g. ConnectTimeout=5")},
                    "How the ssh launcher logs in (OpenSSH client, key-only: BatchMode).");
  auto host = object(
      {required("name", string(), "the host's name in the run (participants name it in `host:`)"),
       required("address", string(),
                "its IP address on the network the hosts share: participants there bind ZeroMQ and DDS "
                "to it (never 0.0.0.0); it must be one of the host's own addresses"),
       with_default("shared_fs", boolean(), "true",
                    "it sees the orchestrator's run directory at the same path; if false its participants "
                    "write under `workdir` and the orchestrator gathers the results at the end"),
       optional("workdir", string(), "where its participants write when shared_fs is false (absolute)"),
       optional("bin_dir", string(), "where the asperity programs are on it (default: the same path as here)"),
       optional("ssh", ssh, "login for the ssh launcher"),
       optional("mpi_host", string(), "its name for mpirun --host (default: the address)")},
      "One machine of the run.");
  return list(host, 1);
}

}  // namespace

SchemaPtr hosts_schema() {
  return object({with_default("launcher", choice({"local", "ssh", "mpirun"}), "ssh",
                              "how participants on other hosts are started: ssh (one OpenSSH session "
                              "each), mpirun (one OpenMPI MPMD launch, each participant an app context) or "
                              "local (every host is this machine; for tests)"),
                 required("hosts", host_list_schema(), "the machines; the one whose address is this machine's runs the "
                                                  "orchestrator and the participants that name no host")},
                "Hosts of a run across several machines (docs/hosts.md).");
}

const Schema& hosts_file_schema() {
  static const Schema s = [] {
    Schema root = *hosts_schema();
    root.fields.insert(root.fields.begin(), with_default("parameters", map_of(any()), "{}", "unused in hosts files"));
    root.doc = "A hosts file: the `hosts:` section of a case, on its own.";
    return root;
  }();
  return s;
}

}  // namespace asperity::cfg
