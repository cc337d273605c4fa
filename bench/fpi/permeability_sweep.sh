#!/bin/bash
# Partitioned fluid-poro iterations per window over the permeability, every decade 1e-6 ... 1e-12 m^2,
# for constant relaxation, Aitken and IQN-ILS on the porous plug (the ctest fpi_permeability_sweep
# runs three of the decades). Writes bench/fpi/permeability_sweep.csv and prints the table.
#   bench/fpi/permeability_sweep.sh [OUT=/tmp/asperity_fpi_sweep]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-/tmp/asperity_fpi_sweep}
/usr/bin/python3 "$root/tests/tools/check_fpi_permeability_sweep.py" "$root/build/bin/orchestrator" \
  "$root/cases/verify/fpi_plug.yaml" "$out" --k 1e-6,1e-7,1e-8,1e-9,1e-10,1e-11,1e-12 \
  --max-iterations 60 --csv "$root/bench/fpi/permeability_sweep.csv"
