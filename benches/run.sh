#!/usr/bin/env bash
# End-to-end benchmark of the shipsim program (issue 12 figures). Usage:
#   benches/run.sh [path/to/shipsim]        (default: target/release/shipsim; build it first with
#                                            `cargo build --release`)
# Prints one line per case: wall time [s], peak resident memory [MB] (GNU time), the load average
# when the case started, the user CPU time, and for the time-domain runs the simulated/wall-time
# and simulated/CPU-time ratios (the latter is the figure that survives a loaded machine). Uses a fresh
# temporary model cache (never the user's), so "cold" means an empty cache and "warm" a second
# run on the same hull and options. Run from the repository root.
set -euo pipefail
BIN=${1:-target/release/shipsim}
[ -x "$BIN" ] || { echo "no executable $BIN (cargo build --release)" >&2; exit 2; }
command -v /usr/bin/time >/dev/null || { echo "needs GNU time at /usr/bin/time" >&2; exit 2; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
export SHIPSIM_CACHE_DIR="$WORK/cache"
LAMBDAS=$(grep -v '^#' validation/s175_peer_case_wavelengths.txt)

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "binary:  $("$BIN" --version)"
printf '%-44s %9s %8s %6s %s\n' case wall_s peak_MB load extra

# run NAME SIMULATED_SECONDS CMD... : one timed case
run() {
  local name=$1 simulated=$2; shift 2
  local load; load=$(cut -d' ' -f1 /proc/loadavg)
  /usr/bin/time -f '%e %M %U' -o "$WORK/t" "$@" >"$WORK/out" 2>"$WORK/err" || {
    echo "$name: failed:" >&2; cat "$WORK/err" >&2; exit 1; }
  read -r wall rss user <"$WORK/t"
  local extra="cpu ${user} s"
  if [ "$simulated" != 0 ]; then
    extra="$extra, simulated/wall = $(awk -v s="$simulated" -v w="$wall" 'BEGIN{ if (w > 0) printf "%.0f", s/w; else print "inf" }')"
    extra="$extra, simulated/cpu = $(awk -v s="$simulated" -v w="$user" 'BEGIN{ if (w > 0) printf "%.0f", s/w; else print "inf" }')"
  fi
  printf '%-44s %9s %8d %6s %s\n' "$name" "$wall" $((rss / 1024)) "$load" "$extra"
}

for hull in tanker containership s175; do
  rm -rf "$SHIPSIM_CACHE_DIR"
  run "$hull: coeffs 0.2:2.0:37 (cold)" 0 "$BIN" coeffs --hull hulls/$hull.toml
  run "$hull: kernels (warm cache)" 0 "$BIN" kernels --hull hulls/$hull.toml
  rm -rf "$SHIPSIM_CACHE_DIR"
  run "$hull: simulate λ/L 2.4, cold cache" 0 "$BIN" simulate --hull hulls/$hull.toml --lambda 2.4
  run "$hull: simulate λ/L 2.4, warm cache" 0 "$BIN" simulate --hull hulls/$hull.toml --lambda 2.4
done
run "tanker: simulate --no-cache" 0 "$BIN" simulate --hull hulls/tanker.toml --lambda 2.4 --no-cache
rm -rf "$SHIPSIM_CACHE_DIR"
RAYON_NUM_THREADS=1 run "s175: rao 0.3:3.0:100 20 kn, 1 thread, cold" 0 \
  "$BIN" rao --hull hulls/s175.toml --lambda 0.3:3.0:100 --speed-knots 20
rm -rf "$SHIPSIM_CACHE_DIR"
start=$(date +%s.%N); peak=0
for kn in 0 5 10 15 20; do
  /usr/bin/time -f '%M' -o "$WORK/m" "$BIN" rao --hull hulls/s175.toml --lambda "$LAMBDAS" \
    --speed-knots $kn >/dev/null
  m=$(cat "$WORK/m"); [ "$m" -gt "$peak" ] && peak=$m
done
end=$(date +%s.%N)
printf '%-44s %9.2f %8d %6s %s\n' "s175: 5 rao runs, peer's 36 λ (cold first)" \
  "$(echo "$end - $start" | bc)" $((peak / 1024)) "$(cut -d' ' -f1 /proc/loadavg)" ""
run "containership: sweep 30 λ/L nonlinear (warm)" 0 \
  "$BIN" sweep --hull hulls/containership.toml --lambda 0.5:3.0:30
"$BIN" simulate --hull hulls/tanker.toml --lambda 2.4 >/dev/null  # warm the tanker
RAYON_NUM_THREADS=1 run "tanker: 3 h nonlinear + MCAP, 1 thread" 10800 \
  "$BIN" simulate --hull hulls/tanker.toml --lambda 2.4 --duration 10800 --out "$WORK/run.mcap"
RAYON_NUM_THREADS=1 run "tanker: 3 h linear, 1 thread" 10800 \
  "$BIN" simulate --hull hulls/tanker.toml --lambda 2.4 --duration 10800 --hydrostatics linear
# Irregular sea (issue 10): JONSWAP Hs 5 m, Tp 12 s, 200 components, nonlinear (Variant F), one
# thread; 900 s (the shortest run the CLI accepts after its ramp is ~800 s), each radiation model.
for radiation in convolution state-space; do
  RAYON_NUM_THREADS=1 run "tanker: JONSWAP 900 s nonlinear, $radiation" 900 \
    "$BIN" simulate --hull hulls/tanker.toml --sea jonswap --hs 5 --tp 12 --duration 900 \
    --radiation $radiation --out "$WORK/sea.mcap"
done
