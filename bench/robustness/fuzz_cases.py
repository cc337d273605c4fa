#!/usr/bin/env python3
"""Case-file fuzzer (issue 25): mutations of every case in cases/ through `orchestrator validate`.

Mutations: a key deleted, a key duplicated, a value's type swapped (number, string, list,
mapping), extreme numbers (0, -1, 1e308, -1e308, 1e-308, nan, inf), the file truncated at a
random byte, random bytes inserted. Every mutant must be answered by validate with exit 0 (a
valid case) or 2 (a message for the user) within the time limit: a crash (signal), an internal
error (exit 3), any other code or a hang is a finding, saved under OUT/findings/.

  fuzz_cases.py ORCHESTRATOR [--count N] [--seed S] [--out DIR] [--timeout SECONDS]
"""
import argparse
import collections
import os
import random
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXTREMES = ["0", "-1", "1e308", "-1e308", "1e-308", ".nan", ".inf", "-.inf", "999999999999"]
SWAPS = ["7", "'text'", "[1, 2]", "{a: 1}", "[]", "{}", "~", "true"]


def cases():
    out = []
    for d, _, files in os.walk(os.path.join(ROOT, "cases")):
        if os.sep + "bad" in d:
            continue
        out += [os.path.join(d, f) for f in files if f.endswith(".yaml")]
    return sorted(out)


KEY = re.compile(r"^(\s*(?:- )?)([A-Za-z_][A-Za-z0-9_]*):(.*)$")


def mutate(text, rng):
    lines = text.split("\n")
    keyed = [i for i, l in enumerate(lines) if KEY.match(l) and not l.lstrip().startswith("#")]
    kind = rng.choice(["delete", "duplicate", "swap", "extreme", "truncate", "bytes", "inline_extreme"])
    if kind in ("delete", "duplicate", "swap", "extreme") and keyed:
        i = rng.choice(keyed)
        m = KEY.match(lines[i])
        if kind == "delete":
            del lines[i]
        elif kind == "duplicate":
            lines.insert(i + 1, lines[i])
        else:
            value = rng.choice(SWAPS if kind == "swap" else EXTREMES)
            lines[i] = f"{m.group(1)}{m.group(2)}: {value}"
        return kind, "\n".join(lines)
    if kind == "inline_extreme":
        nums = list(re.finditer(r"(?<![A-Za-z_])-?\d+(\.\d+)?([eE]-?\d+)?", text))
        if nums:
            n = rng.choice(nums)
            return kind, text[:n.start()] + rng.choice(EXTREMES) + text[n.end():]
    if kind == "truncate":
        return kind, text[:rng.randrange(max(1, len(text)))]
    k = rng.randrange(max(1, len(text)))
    junk = bytes(rng.randrange(256) for _ in range(rng.randint(1, 8))).decode("latin-1")
    return "bytes", text[:k] + junk + text[k:]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("orchestrator")
    ap.add_argument("--count", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "fuzz"))
    ap.add_argument("--timeout", type=float, default=20)
    a = ap.parse_args()
    a.orchestrator = os.path.abspath(a.orchestrator)
    rng = random.Random(a.seed)
    sources = cases()
    counts = collections.Counter()
    findings = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in range(a.count):
            src = rng.choice(sources)
            kind, text = mutate(open(src, encoding="utf-8").read(), rng)
            # In the case's own folder, so that relative mesh paths still resolve.
            path = os.path.join(os.path.dirname(src), f".fuzz_{os.getpid()}_{n}.yaml")
            with open(path, "w", encoding="latin-1") as f:
                f.write(text)
            try:
                p = subprocess.run([a.orchestrator, "validate", path], capture_output=True, text=True,
                                   errors="replace", timeout=a.timeout, cwd=tmp)
                code = p.returncode
                verdict = "valid" if code == 0 else "refused" if code == 2 else f"exit {code}"
                detail = p.stderr[-500:]
            except subprocess.TimeoutExpired:
                verdict, detail = "hang", ""
            finally:
                keep = open(path, encoding="latin-1").read()
                os.remove(path)
            counts[verdict] += 1
            counts[kind + ":" + verdict] += 1
            if verdict not in ("valid", "refused"):
                os.makedirs(os.path.join(a.out, "findings"), exist_ok=True)
                name = os.path.join(a.out, "findings", f"{n:05d}_{kind}_{os.path.basename(src)}")
                open(name, "w", encoding="latin-1").write(keep)
                findings.append((name, verdict, detail))
    print(f"{a.count} mutants of {len(sources)} cases: {counts['valid']} valid, {counts['refused']} refused "
          f"with a message, {a.count - counts['valid'] - counts['refused']} findings")
    for k in sorted(k for k in counts if ":" in k):
        print(f"  {k:28s} {counts[k]}")
    for name, verdict, detail in findings[:20]:
        print(f"FINDING {verdict}: {name}\n  {detail.strip()[-300:]}")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
