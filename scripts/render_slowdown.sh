#!/usr/bin/env bash
# The cost of in-situ rendering: the same run with and without a frame every EVERY steps,
# alternated ROUNDS times so that both see the same machine load. Prints wall times and
# their ratio (the "rendering slowdown"; issue 4 asks for below 1.15).
#
#   scripts/render_slowdown.sh [N=512] [STEPS=3000] [EVERY=50] [ROUNDS=3] [-- extra run options]
#
# The run is the default case (differentially heated cavity, two views at 1280x720) on an
# N x N lattice with the steady-state stop switched off. Needs build/thermosed.
set -euo pipefail
cd "$(dirname "$0")/.."
N=${1:-512}; STEPS=${2:-3000}; EVERY=${3:-50}; ROUNDS=${4:-3}
shift $(( $# < 4 ? $# : 4 )); [ "${1:-}" = "--" ] && shift
bin=build/thermosed
[ -x "$bin" ] || { echo "render_slowdown: $bin not built (scripts/setup.sh test builds it)" >&2; exit 1; }
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
args=(cases/natural-convection-cavity.toml --set domain.nx="$N" --set domain.ny="$N"
      --set run.steady_tolerance=0 --steps "$STEPS" --quiet "$@")
seconds() {  # wall time of one run, from its own report
  "$bin" run "${args[@]}" --out "$work/run" "${@:1}" 2>"$work/log" >/dev/null || { cat "$work/log" >&2; exit 1; }
  sed -n 's/.* in \([0-9.]*\) s (.*/\1/p' "$work/log" | tail -1
}
echo "cavity ${N}x${N}, $STEPS steps, a frame every $EVERY steps, $ROUNDS rounds"
for r in $(seq "$ROUNDS"); do
  t0=$(seconds)
  t1=$(seconds --frames "$work/frames" --every "$EVERY")
  frames=$(grep '^frames:' "$work/log" | cut -d';' -f1)
  echo "round $r: without ${t0} s, with ${t1} s, ratio $(awk -v a="$t1" -v b="$t0" 'BEGIN{printf "%.3f", a/b}')  ($frames)"
done
