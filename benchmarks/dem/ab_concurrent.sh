#!/usr/bin/env bash
# A/B timing of two builds of the one-thread pour on a noisy shared host: both
# builds run at the same time, one per vCPU (taskset), then again with the
# vCPUs swapped. Runs in turn see different states of the host (on the 2-core
# test VM the same binary spread by +-15 % from one run to the next); runs at
# the same time see the same one, so their ratio is what the change did. It
# needs two idle vCPUs and measures one-thread changes only.
#
#   benchmarks/dem/ab_concurrent.sh DRIVER_A DRIVER_B [N beads, default 6000] [pairs, default 2]
# DRIVER_A/B: two builds of dem_pour_protocol_driver (copy one aside before rebuilding).
# Environment: D (bead mm, default 3), CPUS (two vCPU ids, default "0 1").
set -euo pipefail
A="${1:?usage: ab_concurrent.sh DRIVER_A DRIVER_B [N] [pairs]}"
B="${2:?usage: ab_concurrent.sh DRIVER_A DRIVER_B [N] [pairs]}"
N="${3:-6000}"
PAIRS="${4:-2}"
D="${D:-3}"
read -r C0 C1 <<< "${CPUS:-0 1}"
for x in "$A" "$B"; do [ -x "$x" ] || { echo "not an executable: $x" >&2; exit 2; }; done
command -v taskset > /dev/null || { echo "taskset (util-linux) is needed" >&2; exit 2; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
echo "machine: $(nproc) vCPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2); load: $(cut -d' ' -f1-3 /proc/loadavg)"

field() { sed -n "s/.* $2 \\([0-9.]*\\) s.*/\\1/p" "$1"; }
wall() { sed -n 's/.* wall=\([0-9.]*\)s.*/\1/p' "$1"; }

for r in $(seq 1 "$PAIRS"); do
  if [ $((r % 2)) -eq 1 ]; then ca=$C0; cb=$C1; else ca=$C1; cb=$C0; fi
  OMP_NUM_THREADS=1 taskset -c "$ca" "$A" "$D" "$N" 1 > "$TMP/a" 2>&1 &
  pa=$!
  OMP_NUM_THREADS=1 taskset -c "$cb" "$B" "$D" "$N" 1 > "$TMP/b" 2>&1 &
  pb=$!
  wait "$pa" "$pb"
  /usr/bin/python3 - "$r" "$ca" "$cb" "$(wall "$TMP/a")" "$(wall "$TMP/b")" \
      "$(field "$TMP/a" forces)" "$(field "$TMP/b" forces)" <<'PY'
import sys
r, ca, cb = sys.argv[1:4]
wa, wb, fa, fb = map(float, sys.argv[4:])
print(f"pair {r}: A (vCPU {ca}) wall {wa:.2f} s, forces {fa:.2f} s | B (vCPU {cb}) wall {wb:.2f} s, "
      f"forces {fb:.2f} s | B/A wall {wb / wa:.3f}, forces {fb / fa:.3f}")
PY
done
