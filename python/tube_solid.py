#!/usr/bin/python3
"""The elastic tube's solid as a Python participant (swap it in for tube_participant's solid:
participants: {solid: {executable: tube_solid.py}}). The tube law of Degroote et al. (2009)
written for the radius, r = r0 (2 c^2 - p0) / (2 c^2 - p), A = pi r^2, c^2 = E / (2 r0), on the
cells' centres of the tube mesh this participant owns.

  tube_solid.py CASE.yaml --participant NAME [--report FILE] [--set key=value]...
"""
import argparse
import json
import math
import os
import sys
import time

try:
    import asperity_coupling as ac
except ImportError:  # run from the build tree: the module is built into build/python
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
    import asperity_coupling as ac
import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case")
    ap.add_argument("--participant", default="solid")
    ap.add_argument("--report", default="")
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    t0 = time.monotonic()
    p = None
    try:
        config = ac.coupling_config_from_case(a.case, a.set)
        par = ac.case_parameters(a.case, a.set)
        n, L, E = int(par.get("cells", 100)), par.get("length", 10.0), par.get("E", 10000.0)
        r0 = 1 / math.sqrt(math.pi)
        c2, p0 = E / (2 * r0), 0.0
        p = ac.Participant(a.participant, config)
        ac.report_progress(p)  # the orchestrator counts windows from the controller's lines
        x = (np.arange(n) + 0.5) * L / n
        area = np.full(n, math.pi * r0 * r0)
        p.set_mesh("tube", x)
        p.write_data("tube", "area", area)
        p.initialize()
        while p.is_coupling_ongoing():
            pressure = p.read_data("tube", "pressure")
            r = r0 * (2 * c2 - p0) / (2 * c2 - pressure)
            p.write_data("tube", "area", math.pi * r * r)
            p.advance(p.max_time_step_size())
        p.finalize()
        rep = p.report()
        if a.report:
            rep.update({"participant": a.participant, "wall_s": time.monotonic() - t0, "extra": {"dofs": n}})
            with open(a.report, "w") as f:
                json.dump(rep, f, indent=2)
        print(f"tube_solid.py: {rep['windows']} windows, {rep['iterations_total']} coupling iterations")
        return 0
    except Exception as e:  # every error: one message, the peers told, a non-zero exit
        if p is not None:
            p.abort(str(e))
        print(f"tube_solid.py ({a.participant}): error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
