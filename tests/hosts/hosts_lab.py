"""A laboratory of hosts on this machine: network namespaces joined by a bridge, addresses from
198.51.100.0/24 (TEST-NET-2, never routed), an OpenSSH server in each with host keys and one
login key made for the lab (key-only login). Everything it creates it removes on exit, also when
the test fails or is interrupted; every process it starts it ends by PID.

    with Lab(3) as lab:                 # hosts h0 (198.51.100.1), h1 (.2), h2 (.3)
        lab.run(0, [...])               # a command inside h0
        lab.hosts_yaml({...})           # a hosts file for the orchestrator
        lab.cut(2)                      # h2's link down

Root only (namespaces, veth, sshd); `Lab.skip_reason()` says why not otherwise.
"""
import atexit
import os
import shutil
import signal
import subprocess
import sys
import tempfile

SSHD = "/usr/sbin/sshd"
NET = "198.51.100."


def begin(out, sets=()):
    """A lab test's start: exits 77 (skipped) where no lab can be built, else a fresh `out`;
    returns the --set arguments for `sets`."""
    why = Lab.skip_reason()
    if why:
        print("SKIP:", why)
        sys.exit(77)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    return sum((["--set", s] for s in sets), [])


def _sh(*args, check=True, **kw):
    return subprocess.run(list(args), check=check, capture_output=True, text=True, **kw)


class Lab:
    @staticmethod
    def skip_reason():
        if os.geteuid() != 0:
            return "needs root (network namespaces, veth pairs and sshd); CI runs as root"
        if not os.path.exists(SSHD):
            return f"{SSHD} is missing (Debian's openssh-server; ./asperity test installs it)"
        if shutil.which("ip") is None:
            return "the `ip` tool (iproute2) is missing"
        return None

    def __init__(self, n_hosts, first=1):
        self.n = n_hosts
        self.first = first
        self.tag = "%05x" % (os.getpid() & 0xFFFFF)
        self.switch = f"asp{self.tag}sw"
        self.ns = [f"asp{self.tag}h{i}" for i in range(n_hosts)]
        self.addresses = [NET + str(first + i) for i in range(n_hosts)]
        self.dir = tempfile.mkdtemp(prefix=f"asperity-lab-{self.tag}-")
        self.pids = []
        self.made_ns = []

    # -- setup and teardown -------------------------------------------------------------------
    def __enter__(self):
        atexit.register(self.close)
        for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
            signal.signal(s, self._on_signal)
        try:
            self._network()
            self._keys()
            for i in range(self.n):
                self._sshd(i)
        except BaseException:
            self.close()
            raise
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def _on_signal(self, sig, frame):
        self.close()
        sys.exit(128 + sig)

    def _netns(self, name):
        _sh("ip", "netns", "add", name)
        self.made_ns.append(name)
        _sh("ip", "-n", name, "link", "set", "lo", "up")

    def _network(self):
        self._netns(self.switch)
        _sh("ip", "-n", self.switch, "link", "add", "br0", "type", "bridge")
        _sh("ip", "-n", self.switch, "link", "set", "br0", "up")
        for i, ns in enumerate(self.ns):
            self._netns(ns)
            host_end, switch_end = f"a{self.tag}h{i}", f"a{self.tag}s{i}"
            # Made inside the host namespace, so that no interface ever appears in the machine's own.
            _sh("ip", "-n", ns, "link", "add", host_end, "type", "veth", "peer", "name", switch_end,
                "netns", self.switch)
            _sh("ip", "-n", self.switch, "link", "set", switch_end, "master", "br0", "up")
            _sh("ip", "-n", ns, "addr", "add", self.addresses[i] + "/24", "dev", host_end)
            _sh("ip", "-n", ns, "link", "set", host_end, "up")

    def _keys(self):
        self.login_key = os.path.join(self.dir, "login")
        _sh("ssh-keygen", "-q", "-t", "ed25519", "-N", "", "-f", self.login_key)
        shutil.copy(self.login_key + ".pub", os.path.join(self.dir, "authorized_keys"))
        self.known_hosts = os.path.join(self.dir, "known_hosts")
        with open(self.known_hosts, "w") as kh:
            for i in range(self.n):
                key = os.path.join(self.dir, f"host{i}")
                _sh("ssh-keygen", "-q", "-t", "ed25519", "-N", "", "-f", key)
                kh.write(self.addresses[i] + " " + " ".join(open(key + ".pub").read().split()[:2]) + "\n")

    def _sshd(self, i):
        os.makedirs("/run/sshd", exist_ok=True)  # its privilege-separation directory
        conf = os.path.join(self.dir, f"sshd{i}.conf")
        with open(conf, "w") as f:
            f.write(f"""ListenAddress {self.addresses[i]}
Port 22
HostKey {self.dir}/host{i}
AuthorizedKeysFile {self.dir}/authorized_keys
PidFile none
PermitRootLogin prohibit-password
PasswordAuthentication no
KbdInteractiveAuthentication no
UsePAM no
StrictModes no
X11Forwarding no
AllowTcpForwarding no
ClientAliveInterval 1
ClientAliveCountMax 3
""")
        log = open(os.path.join(self.dir, f"sshd{i}.log"), "w")
        p = subprocess.Popen(["ip", "netns", "exec", self.ns[i], SSHD, "-D", "-e", "-f", conf],
                             stdout=log, stderr=log)
        self.pids.append(p)
        # Ready when it answers.
        for _ in range(100):
            r = self.ssh(i, "true", check=False, from_host=i)
            if r.returncode == 0:
                return
            if p.poll() is not None:
                break
            subprocess.run(["sleep", "0.05"])
        raise RuntimeError(f"sshd in {self.ns[i]} did not come up: " + open(log.name).read())

    def close(self):
        for p in self.pids:
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(3)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        self.pids = []
        for ns in reversed(self.made_ns):
            _sh("ip", "netns", "del", ns, check=False)
        self.made_ns = []
        if os.path.isdir(self.dir) and not os.environ.get("ASPERITY_LAB_KEEP"):
            shutil.rmtree(self.dir, ignore_errors=True)

    # -- use -----------------------------------------------------------------------------------
    def command(self, i, argv):
        return ["ip", "netns", "exec", self.ns[i]] + list(argv)

    def run(self, i, argv, **kw):
        return subprocess.run(self.command(i, argv), capture_output=True, text=True, **kw)

    def popen(self, i, argv, **kw):
        p = subprocess.Popen(self.command(i, argv), **kw)
        self.pids.append(p)
        return p

    def ssh(self, i, command, check=True, from_host=0):
        return subprocess.run(self.command(from_host, [
            "ssh", "-T", "-o", "BatchMode=yes", "-o", "ConnectTimeout=3", "-i", self.login_key, "-o",
            "UserKnownHostsFile=" + self.known_hosts, "-o", "LogLevel=ERROR", "root@" + self.addresses[i], command]),
            capture_output=True, text=True, check=check)

    def cut(self, i):
        _sh("ip", "-n", self.switch, "link", "set", f"a{self.tag}s{i}", "down")

    def host_entry(self, i, **extra):
        e = {"name": f"h{i}", "address": self.addresses[i],
             "ssh": {"user": "root", "key": self.login_key, "known_hosts": self.known_hosts}}
        e.update(extra)
        return e

    def hosts_yaml(self, path, launcher="ssh", entries=None):
        import json
        entries = entries if entries is not None else [self.host_entry(i) for i in range(self.n)]
        with open(path, "w") as f:  # JSON is YAML
            json.dump({"launcher": launcher, "hosts": entries}, f, indent=1)
        return path
