#!/bin/bash
# The wall-time split of a capsule run (capsflow bench shear --split), before and after issue 13,
# on 1 and 2 threads, the four runs interleaved in every repeat (the machine is shared).
# "before" = the branch point dde9b56 plus only the timing scopes (common/profile.*, one line per
# kernel, bench shear's --split), built in $WORK/before; "after" = this tree's build.
#   bash verification/fluid/split_before_after.sh N REFINE T_END REPEATS OUT_PREFIX
#   bash verification/fluid/split_before_after.sh 64 3 10 3 verification/results/fluid/split_n64
# then: /usr/bin/python3 verification/fluid/summarize_split.py OUT_PREFIX
set -euo pipefail
N=$1; R=$2; T=$3; REP=$4; OUT=$5
SRC=$(cd "$(dirname "$0")/../.." && pwd)
WORK=${WORK:-/tmp/capsflow_split}
AFTER=${AFTER:-$SRC/build/apps/capsflow}
BEFORE=$WORK/before/build/apps/capsflow
if [ ! -x "$BEFORE" ]; then
  rm -rf "$WORK/before" && mkdir -p "$WORK/before"
  git -C "$SRC" archive dde9b56 | tar -x -C "$WORK/before"
  for f in common/profile.hpp common/profile.cpp common/CMakeLists.txt common/atomic_write.cpp \
           coupling/diagnostics.cpp coupling/shell_structure.cpp apps/cmd_bench_shear.cpp; do
    cp "$SRC/$f" "$WORK/before/$f"
  done
  (cd "$WORK/before" && /usr/bin/python3 - <<'PY'
p = 'coupling/spreading.cpp'
s = open(p).read()
for a in ['void Stencil::build(const fluid::Grid& g, const Points& X, const char* what) {\n',
          'void spread(const Stencil& s, const Points& F, fluid::MacField& f, bool accumulate) {  // eq. (49)\n',
          'void interpolate(const Stencil& s, const fluid::MacField& u, Points& U) {  // eq. (57)\n']:
    s = s.replace(a, a + '  const profile::Scope prof(profile::kSpread);\n')
s = s.replace('#include "common/error.hpp"\n', '#include "common/error.hpp"\n#include "common/profile.hpp"\n', 1)
open(p, 'w').write(s)
p = 'fluid/stokes_fft.cpp'
s = open(p).read()
a = 'void StokesFFT::solve(const MacField& f, MacField& u, Field& p, const Walls& walls, const Field* q) {\n'
s = s.replace(a, a + '  const profile::Scope prof(profile::kFluid);\n')
s = s.replace('#include "common/timer.hpp"\n', '#include "common/profile.hpp"\n#include "common/timer.hpp"\n', 1)
open(p, 'w').write(s)
PY
  )
  /usr/bin/python3 - "$WORK/before/fluid/unsteady.cpp" <<'PY'
import sys
p = sys.argv[1]
s = open(p).read()
s = s.replace('void UnsteadyStokes::step(const MacField& f, double dt) {\n',
              'void UnsteadyStokes::step(const MacField& f, double dt) {\n  const profile::Scope prof(profile::kFluid);\n')
s = s.replace('#include <limits>\n', '#include <limits>\n\n#include "common/profile.hpp"\n', 1)
open(p, 'w').write(s)
PY
  nice -n 10 cmake -S "$WORK/before" -B "$WORK/before/build" -DCMAKE_BUILD_TYPE=Release > /dev/null
  nice -n 10 cmake --build "$WORK/before/build" -j2 --target capsflow > /dev/null
fi
mkdir -p "$(dirname "$OUT")"
for rep in $(seq 1 "$REP"); do
  for v in before after; do
    b=$BEFORE; [ $v = after ] && b=$AFTER
    nice -n 10 "$b" bench shear --split --threads 1,2 --repeats 1 --t-end "$T" --set flow.n="$N" \
      --set capsule.refine="$R" --out "$WORK/scratch_$v" --json > "${OUT}_${v}_$rep.json"
    echo "$(date +%T) $v repeat $rep, load average $(cut -d' ' -f1-3 /proc/loadavg)" >> "${OUT}.log"
  done
done
