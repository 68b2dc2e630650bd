#!/bin/sh
# Regenerates every figure of docs/paper.md (and the body plans of docs/hull-format.md) from the
# repository root: `sh docs/figures/make.sh`. Uses the release binary (`cargo build --release -p
# shipsim-cli`) and the model cache (set SHIPSIM_CACHE_DIR to keep it elsewhere).
set -eu
S=${SHIPSIM:-target/release/shipsim}
F=docs/figures

# Body plans (docs/hull-format.md).
$S hull plot --hull hulls/containership.toml --out $F/body-plan-containership.png
$S hull plot --hull hulls/containership-real.toml --out $F/body-plan-containership-real.png

# Figs 2-3: non-dimensional damping of the tanker against the encounter frequency.
$S coeffs --hull hulls/tanker.toml --omega 0.2:4.0:39 --plot $F/fig02-03-damping-tanker.png > /dev/null

# Figs 4-5: retardation functions of the tanker.
$S kernels --hull hulls/tanker.toml --plot $F/fig04-05-kernels-tanker.png > /dev/null

# Figs 6-13: linear and nonlinear time histories, H/lambda = 1/40, Table 1 speeds, last 90 s.
$S simulate --hull hulls/tanker.toml --lambda 2.4 --plot $F/fig06-07-tanker-2.4.png --plot-window 90 > /dev/null
$S simulate --hull hulls/tanker.toml --lambda 1.4 --plot $F/fig08-09-tanker-1.4.png --plot-window 90 > /dev/null
$S simulate --hull hulls/containership.toml --lambda 1.4 --plot $F/fig10-11-containership-1.4.png --plot-window 90 > /dev/null
$S simulate --hull hulls/containership-real.toml --lambda 1.4 --plot $F/fig10-11-containership-real-1.4.png --plot-window 90 > /dev/null
$S simulate --hull hulls/containership.toml --lambda 2.0 --plot $F/fig12-13-containership-2.0.png --plot-window 90 > /dev/null
$S simulate --hull hulls/containership-real.toml --lambda 2.0 --plot $F/fig12-13-containership-real-2.0.png --plot-window 90 > /dev/null

# A recorded run plotted from its MCAP file (same figure from the file).
$S simulate --hull hulls/tanker.toml --lambda 1.4 --out $F/run-tanker-1.4.mcap > /dev/null
$S plot $F/run-tanker-1.4.mcap --out $F/mcap-tanker-1.4.png --window 90 > /dev/null
rm -f $F/run-tanker-1.4.mcap

# Irregular sea: a 300 s stretch after the ramp.
$S simulate --hull hulls/containership-real.toml --sea jonswap --hs 6 --tp 12 --duration 1800 --plot $F/irregular-containership-real.png --plot-window 300 > /dev/null

# Figs 14-15: pseudo-transfer functions.
$S sweep --hull hulls/tanker.toml --lambda 0.5:3.0:11 --plot $F/fig14-tanker.png > /dev/null
$S sweep --hull hulls/containership.toml --lambda 0.5:3.0:11 --plot $F/fig15-containership.png > /dev/null
$S sweep --hull hulls/containership-real.toml --lambda 0.5:3.0:11 --plot $F/fig15-containership-real.png > /dev/null
