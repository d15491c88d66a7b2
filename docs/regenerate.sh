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
#   docs/regenerate.sh --sweeps             the sweeps whose tables docs/calibration.md and
#                                           docs/pincer.md print, each row checked on its page
# The other tables of docs/pincer.md come from the examples its page names.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v alvis-tui >/dev/null; then
    cargo build --release --locked
    alvis-tui() { target/release/alvis-tui "$@"; }
fi
mode=${1:-}
[ $# -gt 0 ] && shift
case $mode in
    "" | --seeds | --only-seeds | --sweeps) ;;
    *) echo "docs/regenerate.sh: unknown option '$mode' (see the comment at its top)" >&2; exit 2 ;;
esac
if [ -z "$mode" ] || [ "$mode" = --seeds ]; then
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
if [ "$mode" = --sweeps ]; then
    # `sweep PAGE NAME ARGS...`: `alvis-tui sweep ARGS...` as PAGE spells it; every row
    # it prints must be a row of PAGE. Times: one core of the AMD EPYC (Zen 3),
    # `--threads 1`, CPU time.
    mkdir -p target/sweeps
    status=0
    sweep() {
        local page=$1 out=target/sweeps/$2.md
        shift 2
        alvis-tui sweep "$@" --threads 1 > "$out"
        if grep '^| ' "$out" | grep -Fvxq -f "$page"; then
            echo "$page: rows of \`alvis-tui sweep $*\` not on the page:" >&2
            grep '^| ' "$out" | grep -Fvx -f "$page" >&2
            status=1
        fi
    }
    sweep docs/calibration.md first --grid alvis.k_r=0.5,1,2,4,8 --grid alvis.eta=0.03,0.1,0.3 --grid alvis.p_minus=0.003,0.01,0.03,0.1 --reps 20 --goals 500  # with the next two, 167 s
    sweep docs/calibration.md second --grid alvis.k_r=8,16,32 --grid alvis.eta=0.3,0.5,0.8 --grid alvis.p_minus=0.01,0.02,0.03,0.05 --reps 20 --goals 500
    sweep docs/calibration.md third --grid alvis.k_r=32,128,1000 --grid alvis.eta=0.4,0.6 --grid alvis.p_minus=0.05,0.1 --grid alvis.p_plus=0.3,1,3 --reps 20 --goals 500
    sweep docs/pincer.md pincer-k1 --preset pincer --grid alvis.k_r=1,1.5 --grid alvis.eta=0.3 --grid alvis.p_minus=0.03 --reps 20 --goals 500  # with the next, 364 s
    sweep docs/pincer.md pincer --preset pincer --grid alvis.k_r=2,4,8,16 --grid alvis.eta=0.1,0.3,0.8 --grid alvis.p_minus=0.003,0.01,0.03,0.1 --reps 20 --goals 500
    exit $status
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
