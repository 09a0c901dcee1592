#!/bin/bash
# A big chaos map on a Slurm cluster: one array task per tile, then one join that waits for
# them all. From a folder every node sees, with `twolinks` on each node's PATH:
#
#   SIZE=65536 K=16 DURATION=10 bash docs/slurm-map.sh submit
#
# submits K×K tile tasks (`--array=0-(K²−1)`) and a join that runs once all of them succeeded
# (`--dependency=afterok`). Task n computes tile I = n mod K, J = n div K (both from zero) of
# K×K; a tile may hold at most 4096² pixels, so K ≥ SIZE/4096. The tiles land in
# $OUT/tile-I-J.csv, the joined map in $OUT/map.png and the zoomable pyramid in $OUT/pyramid/.
# See docs/map-cluster.md for what a size costs.
#
# Also runnable without Slurm, one task at a time (what the CLI's tests do):
#   SLURM_ARRAY_TASK_ID=5 SIZE=64 K=4 bash docs/slurm-map.sh tile
#SBATCH --job-name=twolinks-map
#SBATCH --cpus-per-task=16
#SBATCH --time=02:00:00
#SBATCH --output=twolinks-map-%A_%a.log
set -euo pipefail

SIZE=${SIZE:-65536}
K=${K:-16}
DURATION=${DURATION:-10}
OUT=${OUT:-twolinks-map}
TWOLINKS=${TWOLINKS:-twolinks}
export SIZE K DURATION OUT TWOLINKS

case "${1:-}" in
  submit)
    mkdir -p "$OUT"
    # `sbatch --parsable` prints the array's job id; the join depends on all of its tasks.
    tiles=$(sbatch --parsable --array=0-$((K * K - 1)) "$0" tile)
    sbatch --dependency=afterok:"$tiles" --job-name=twolinks-join --cpus-per-task=1 "$0" join
    ;;
  tile)
    n=${SLURM_ARRAY_TASK_ID:?run as an array task (sbatch --array) or set SLURM_ARRAY_TASK_ID}
    I=$((n % K))
    J=$((n / K))
    "$TWOLINKS" map --size "$SIZE" --duration "$DURATION" --tile "$I,$J,$K" \
      --format csv --out "$OUT/tile-$I-$J.csv"
    ;;
  join)
    # The tiles say their run; the join checks they are all K² tiles of one run.
    "$TWOLINKS" map --join "$OUT"/tile-*-*.csv --format png --out "$OUT/map.png"
    "$TWOLINKS" map --join "$OUT"/tile-*-*.csv --format tiles --out "$OUT/pyramid"
    ;;
  *)
    echo "usage: bash docs/slurm-map.sh submit|tile|join (see its first lines)" >&2
    exit 2
    ;;
esac
