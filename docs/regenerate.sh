#!/usr/bin/env bash
# Regenerates every figure and table file in docs/ from the commands the guide
# shows beside them. Run it in the checkout; `alvis-tui` is the installed binary
# (cargo install --locked --path .) or, by default, the checkout's release build.
# It takes about 20 minutes on 2 cores; afterwards `git status` should show
# nothing changed (no file carries a machine-dependent rate).
# docs/calibration.md and docs/pincer.md are assembled from `sweep` and
# example output as their own pages say, and are not remade here.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v alvis-tui >/dev/null; then
    cargo build --release --locked
    alvis-tui() { target/release/alvis-tui "$@"; }
fi
alvis-tui --headless --plot docs/figure7.svg
alvis-tui --headless --compare --out docs/compare.md --plot docs/compare.svg
alvis-tui --headless --per-key --plot-keys docs/keys-paper.svg > /dev/null
alvis-tui --headless --per-key --set alvis.recording=move-towards --plot-keys docs/keys-move-towards.svg > /dev/null
alvis-tui --headless --per-key --set alvis.p_minus=0.01 --plot-keys docs/keys-p-minus-0.01.svg > /dev/null
alvis-tui --headless --per-key --set alvis.p_minus=0.01 --set alvis.recording=inside-margin \
    --set alvis.record_margin=0.25 --plot-keys docs/keys-p-minus-0.01-inside-margin.svg > /dev/null
alvis-tui --headless --generalise --out docs/generalise.md --plot docs/generalise.svg
alvis-tui --headless --preset pincer --plot docs/pincer-figure7.svg
alvis-tui sensitivity --out docs/sensitivity.md --plot docs/sensitivity.svg
git status --short docs

# With --seeds, also the runs pooled over base seeds that docs/results-seeds.md and
# the results pages quote (their figures are in the pages' text, not in files here):
# each command exactly as the pages show it, its table written to target/pooled/
# to compare with the page. Times on one core of the AMD EPYC (Zen 3) under load,
# `--threads 1`: see each line; the ablations over seeds dominate.
[ "${1:-}" = "--seeds" ] || exit 0
mkdir -p target/pooled
# `pooled NAME alvis-tui ARGS...`: the page's command, spelled as the page spells it.
pooled() {
    local name=$1
    shift 2
    echo "alvis-tui $*  > target/pooled/$name.md" >&2
    alvis-tui "$@" > "target/pooled/$name.md"
}
pooled paper alvis-tui --headless --seeds 1..8
pooled pincer alvis-tui --headless --preset pincer --seeds 1..8
pooled goals-as-inputs alvis-tui --headless --set alvis.goals_as=inputs --seeds 1..8
pooled generalise alvis-tui --headless --generalise --seeds 1..8
pooled edge alvis-tui --headless --compare --contenders edge --seeds 1..8
pooled sensitivity alvis-tui sensitivity --seeds 1..4 --no-grid --reps 2
pooled ablations alvis-tui --headless --compare --seeds 1..4
