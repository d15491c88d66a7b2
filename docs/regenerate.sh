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
