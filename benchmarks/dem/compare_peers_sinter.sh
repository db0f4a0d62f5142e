#!/usr/bin/env bash
# The same polydisperse sinter pour with three engines, one after the other on this
# machine: `sinterbed pack` (1 and 2 threads), LAMMPS and LIGGGHTS (one core each).
#
#   benchmarks/dem/compare_peers_sinter.sh                     # 70 mm x 200 mm bed
#   benchmarks/dem/compare_peers_sinter.sh --D 0.05 --H 0.08 --freeboard 0.06   # quick
# Every option goes to sinter_peer_decks.py decks (--D, --H, --freeboard, --tsettle,
# --K, --N, --seed, ...). Environment: SINTERBED (default build-P/bin/sinterbed), OUT
# (default ./peers-sinter), THREADS (default "1 2"), ENGINES (default
# "sinterbed lammps liggghts"; a subset reuses the others' runs in OUT), PEER (the
# folder with porosity.py, default /work/shared/peers/liggghts).
#
# The bed: the truncated base-case sieve table (4.75-10 / 2-4.75 / 1-2 / 0.5-1 mm, mass
# 0.51143201 / 0.397513037 / 0.0787204172 / 0.0123345367) as 3 discrete sizes per class
# (log-midpoints, equal numbers within a class, class numbers keeping the mass
# fractions); granules 2000 kg/m3, E 1.05e5 Pa, nu 0.25; walls and bottom steel
# (E 2e11 Pa, nu 0.3, in series with the granule: E* = 1.12e5 Pa against 5.6e4 Pa between
# granules). e 0.1, mu 1, mu_r 0.15 against granules and walls alike. No adhesion.
# N from 0.6 of the target bed volume; no lid.
#
# Contact laws (the same law in all three; which one and how the numbers map):
#   normal     sinterbed `normal = "hertz"`: Fn = 4/3 E* sqrt(R* d) d + gn vn,
#              gn = 2 sqrt(5/6) |beta| sqrt(Sn m*), Sn = 2 E* sqrt(R* d),
#              beta = ln e / sqrt(ln^2 e + pi^2).  LIGGGHTS `model hertz`: the same.
#              LAMMPS `hertz k_n` with k_n = 4/3 E* (per pair, given explicitly: the wall
#              fix of this LAMMPS build gives E* = E/(2(1-nu)) and a wrong Mindlin
#              stiffness for hertz/material, measured) and `damping tsuji`, whose
#              eta = alpha(c) sqrt(m* k_n a) is the same form with alpha = sqrt(5)|beta|
#              = 1.3219 for e = 0.1; LAMMPS turns its coefficient c into alpha by Tsuji's
#              polynomial, so c is the polynomial's root, c = -0.011139 (c = 0.1 would
#              give alpha = 0.936 and a measured restitution of 0.235; with c = -0.011139
#              a LAMMPS collision rebounds at 0.0998, wall and pair).
#   tangential sinterbed `tangential = "history"`, LIGGGHTS `tangential history`: spring
#              kt = 8 G* sqrt(R* d) on the accumulated, rotated displacement, dashpot
#              gt = sqrt(St/Sn) gn, Coulomb cap mu |Fn| (spring cut to the cap, no dashpot
#              while sliding). LAMMPS `tangential mindlin k_t x_gamma mu` with
#              k_t = 8 G*, x_gamma = sqrt(4 G*/E*) (its dashpot is x_gamma times the normal
#              one): the same spring and dashpot; LAMMPS caps spring + dashpot together.
#   rolling    sinterbed `rolling = "elastic-plastic"` = LIGGGHTS `rolling_friction
#              epsd2` (Ai et al. model C, no viscous part): kr = 2.25 mu_r^2 R*^2 kn,
#              kn = 4/3 E* sqrt(R* d), torque capped at mu_r R* |Fn|. LAMMPS has no
#              overlap-dependent rolling spring: `rolling sds k_R 0 mu_r` (torque
#              k_R R*^2 theta, same cap) with k_R = 2.25 mu_r^2 kn at a reference contact,
#              two d32 granules (granule and wall) at an overlap of 1 % of d32. The
#              epsd2 law is off LIGGGHTS' optimised list (its warning: up to 20 % slower).
#   Not the same: LAMMPS' cylinder wall is curved (R* from the wall's curvature), the
#   others' flat; the peers' random placement and sinterbed's differ (sinterbed fills
#   each batch by mass, the peers by number), so N per batch and positions differ.
# Pour: a batch every n steps into the slab r < R - 0.6 d_max, H_pot - 40 mm < z <
# H_pot - 0.6 d_max, at 8 % solids (number: 0.08 V_slab / mean particle volume; at 15 %
# sinterbed, which places a batch in drawn order and stops at the first particle that
# does not fit, falls behind and needs more batches), all released at -1 m/s;
# n = (fall time of the slab's height from 1 m/s) / dt, so a batch has left the slab when
# the next comes. LIGGGHTS: its insert/rate/region. LAMMPS: fix pour crowds its particles
# at the top of the slab (height drawn as hi - u^2 (hi - lo), speed of a fall from the
# top) and falls short of the batch, so the generator places each batch (coarsest first,
# as LIGGGHTS does) into a data file that the deck reads in (read_data add append) every
# n steps. Then a fixed settle time. dt = 0.15 t_Rayleigh of the smallest size, fixed.
# Skin 0.25 of the smallest diameter in all three; LAMMPS `neighbor bin` (`multi` with
# one collection per sieve class, --lammps-neighbor multi, built its lists 6.7 times
# slower here: 5.4 s against 0.80 s for 386 builds of 2000 granules), LIGGGHTS `bin`.
# Both peers lose a few granules ("Lost atoms": 14 and 15 of 11 844 on the 50 mm column,
# sinterbed none); likely through a wall, whose plane or cylinder pushes a sphere outwards
# once its centre has crossed it (not traced). The report gives each engine's final count.
# Figures: particle-steps = sum over steps of the particle count (sinterbed: its own
# count; the peers: each batch from the step it is inserted in, from their logs);
# particle-steps/s = that / time-stepping wall time (sinterbed's `wall time`, the peers'
# summed `Loop time`); CPU seconds = user + sys of the whole process (/usr/bin/time);
# porosity from the peer's porosity.py (cylinder D) on every bed.
set -euo pipefail
HERE="$(cd "$(dirname "$0")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
PEER="${PEER:-/work/shared/peers/liggghts}"
PY=/usr/bin/python3
SINTERBED="${SINTERBED:-$ROOT/build-P/bin/sinterbed}"
OUT="${OUT:-$PWD/peers-sinter}"
THREADS="${THREADS:-1 2}"
ENGINES="${ENGINES:-sinterbed lammps liggghts}"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
need=""
command -v lmp >/dev/null || need="$need lammps"
command -v liggghts >/dev/null || need="$need liggghts"
if [ -n "$need" ]; then echo "installing$need"; apt-get install -y -qq --no-install-recommends $need >/dev/null; fi
[ -x "$SINTERBED" ] || { echo "SINTERBED = $SINTERBED: not an executable (build it: cmake --build build-P --target sinterbed)" >&2; exit 2; }
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2); load: $(cut -d' ' -f1-3 /proc/loadavg)"
$PY "$HERE/sinter_peer_decks.py" decks "$OUT" "$@"
D=$($PY -c "import json,sys; print(json.load(open(sys.argv[1]))['D'])" "$OUT/protocol.json")

porosity() { $PY "$PEER/porosity.py" "$1" --D "$D" --json "$2" > /dev/null; }

for eng in $ENGINES; do
  case "$eng" in
    lammps|liggghts)
      L="$OUT/$eng"; rm -rf "$L"; mkdir -p "$L"
      bin=lmp; [ "$eng" = liggghts ] && bin=liggghts
      echo "=== $eng (1 core), load $(cut -d' ' -f1 /proc/loadavg)"
      # NB: this LIGGGHTS build crashes with -screen none; the screen goes to a file.
      (cd "$L" && /usr/bin/time -f "%U %S" -o cpu.txt $bin -in "$OUT/$eng.in" -var dir "$OUT" -nocite -log log.lammps > screen.txt 2>&1) \
        || { echo "$eng failed: tail of $L/screen.txt"; tail -20 "$L/screen.txt"; exit 1; }
      echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
      porosity "$L/final.dump" "$L/porosity.json"
      ;;
    sinterbed)
      for t in $THREADS; do
        S="$OUT/sinterbed_t$t"; rm -rf "$S"
        echo "=== sinterbed ($t thread(s)), load $(cut -d' ' -f1 /proc/loadavg)"
        /usr/bin/time -f "%U %S" -o "$S.cpu" "$SINTERBED" pack "$OUT/recipe.toml" -o "$S" --threads "$t" --quiet > "$S.txt"
        echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
        $PY "$HERE/sinter_peer_decks.py" xyzr "$S/bed.h5" "$S/xyzr.txt"
        porosity "$S/xyzr.txt" "$S/porosity.json"
      done
      ;;
    *) echo "ENGINES: unknown engine '$eng' (allowed: sinterbed lammps liggghts)" >&2; exit 2;;
  esac
done
$PY "$HERE/sinter_peer_decks.py" report "$OUT" --threads $THREADS
