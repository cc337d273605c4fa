#!/usr/bin/env python3
"""The installed coupling library works for a project outside asperity's tree.

  check_installed_package.py BUILD_DIR WORK_DIR

Installs BUILD_DIR into WORK_DIR/prefix (cmake --install), configures and builds
tests/install/external against it with find_package(asperity_coupling), runs its two
participants coupled (two springs in series: the joint's displacement F / (k1 + k2) = 2, the
force 6) and checks that the installed headers include no protobuf, ZeroMQ, DDS or Eigen header
(what the library links: check_layers.py).
"""
import json
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.join(os.path.dirname(HERE), "tools")


def run(cmd, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if p.returncode != 0:
        print("FAIL:", " ".join(cmd), "\n", p.stdout[-3000:], p.stderr[-3000:])
        sys.exit(1)
    return p.stdout


def main():
    build, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    prefix = os.path.join(work, "prefix")
    run(["cmake", "--install", build, "--prefix", prefix])
    expect_lib = os.path.exists(os.path.join(prefix, "lib", "libasperity_coupling.so"))
    fails = []

    def expect(ok, what):
        print(("ok:   " if ok else "FAIL: ") + what)
        if not ok:
            fails.append(what)

    expect(expect_lib, "lib/libasperity_coupling.so installed")
    headers = []
    for root, _, files in os.walk(os.path.join(prefix, "include")):
        headers += [os.path.join(root, f) for f in files]
    includes = set()
    for h in headers:
        includes |= set(re.findall(r'#include [<"]([^>"]+)[>"]', open(h).read()))
    expect(not any(re.search(r"pb\.h|zmq|dds|Eigen", i) for i in includes),
           f"installed headers include no transport or Eigen header ({sorted(includes)})")
    ext = os.path.join(work, "external")
    run(["cmake", "-S", os.path.join(HERE, "external"), "-B", ext, f"-DCMAKE_PREFIX_PATH={prefix}"])
    run(["cmake", "--build", ext])
    exe = os.path.join(ext, "two_springs")
    out = os.path.join(work, "run")
    run([sys.executable, os.path.join(TOOLS, "run_coupled.py"), "--out", out, "--timeout", "60",
         "--participant", "left", f"{exe} left {{report}}", "--participant", "right", f"{exe} right {{report}}"])
    left, right = (json.load(open(os.path.join(out, n + ".json"))) for n in ("left", "right"))
    expect(abs(left["value"] - 2) < 1e-10 and abs(right["value"] - 6) < 1e-9 and left["windows"] == 3,
           f"the external participants converge to u = 2, f = 6 in 3 windows: {left} {right}")
    sys.exit(1 if fails else 0)


if __name__ == "__main__":
    main()
