#!/usr/bin/env bash
# Regenerates every figure and table file in docs/ from the commands the guide
# shows beside them. Run it in the checkout; `alvis-tui` is the installed binary
# (cargo install --locked --path .) or, by default, the checkout's release build.
# It takes about 20 minutes on 2 cores; afterwards `git status` should show
# nothing changed (no file carries a machine-dependent rate).
#
#   docs/regenerate.sh                      the figure and table files in docs/
#   docs/regenerate.sh --seeds              those, then the runs pooled over seeds
#   docs/regenerate.sh --only-seeds [NAME]...  the pooled runs alone (only those NAMEd)
# docs/calibration.md and docs/pincer.md are assembled from `sweep` and
# example output as their own pages say, and are not remade here.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v alvis-tui >/dev/null; then
    cargo build --release --locked
    alvis-tui() { target/release/alvis-tui "$@"; }
fi
mode=${1:-}
[ $# -gt 0 ] && shift
if [ "$mode" != --only-seeds ]; then
    alvis-tui --headless --plot docs/figure7.svg
    alvis-tui --headless --compare --out docs/compare.md --plot docs/compare.svg
    alvis-tui --headless --per-key --plot-keys docs/keys-paper.svg > /dev/null
    alvis-tui --headless --per-key --set alvis.recording=move-towards --plot-keys docs/keys-move-towards.svg > /dev/null
    alvis-tui --headless --per-key --set alvis.p_minus=0.01 --plot-keys docs/keys-p-minus-0.01.svg > /dev/null
    alvis-tui --headless --per-key --set alvis.p_minus=0.01 --set alvis.recording=inside-margin \
        --set alvis.record_margin=0.25 --plot-keys docs/keys-p-minus-0.01-inside-margin.svg > /dev/null
    alvis-tui --headless --generalise --out docs/generalise.md --plot docs/generalise.svg
    alvis-tui --headless --preset pincer --plot docs/pincer-figure7.svg
    alvis-tui sensitivity --out docs/sensitivity.md --plot docs/sensitivity.svg  # 232 s of CPU on one core
    git status --short docs
fi
[ "$mode" = --seeds ] || [ "$mode" = --only-seeds ] || exit 0

# The runs pooled over base seeds that docs/results-seeds.md and the results pages
# quote (their figures are in the pages' text; the sensitivity study's also in
# docs/sensitivity-seeds.md and .svg): each command
# exactly as the pages show it, its output written to target/pooled/NAME.md to
# compare with the page. Times: one core of the AMD EPYC (Zen 3), `nice -n 10
# --threads 1`, CPU time (wall time is longer on a shared machine); the
# ablations over seeds dominate.
mkdir -p target/pooled
# `pooled NAME alvis-tui ARGS...`: the page's command, spelled as the page spells it.
pooled() {
    local name=$1
    shift 2
    if [ ${#only[@]} -gt 0 ] && [[ ! " ${only[*]} " == *" $name "* ]]; then
        return
    fi
    echo "alvis-tui $*  > target/pooled/$name.md" >&2
    alvis-tui "$@" > "target/pooled/$name.md"
}
only=("$@")
pooled paper alvis-tui --headless --seeds 1..8                                  # about 50 s
pooled pincer alvis-tui --headless --preset pincer --seeds 1..8                 # not timed here
pooled goals-as-inputs alvis-tui --headless --set alvis.goals_as=inputs --seeds 1..8  # not timed here
pooled generalise alvis-tui --headless --generalise --seeds 1..8                # not timed here
pooled per-key alvis-tui --headless --per-key --seeds 1..8                      # 34 s
pooled edge alvis-tui --headless --compare --contenders edge --seeds 1..8       # about 3 minutes
pooled sensitivity alvis-tui sensitivity --seeds 1..4 --no-grid --out docs/sensitivity-seeds.md --plot docs/sensitivity-seeds.svg  # 7.5 minutes
pooled ablations alvis-tui --headless --compare --seeds 1..8                    # 13.5 minutes
