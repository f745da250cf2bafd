#!/usr/bin/env bash
# A safety sweep split over a Slurm job array: task K of N runs shard K/N of the episodes and
# writes its report; `glissade stress --merge` then gives the whole sweep's report, the same as
# one machine running it all. Submit from the repository (or set GLISSADE):
#
#   mkdir -p out/sweep
#   sbatch --array=1-16 --export=ALL,EPISODES=1000000,SEED=1,OUT=out/sweep scripts/slurm/stress-array.sbatch
#   # when the array is done:
#   build/bin/glissade stress --merge out/sweep/shard-*.json
#
# EPISODES (the whole sweep), SEED, OUT (a directory every node can write) are required;
# MODES (colon separated, e.g. tr-tr:qp, since --export splits at commas), EPISODE_S and THREADS
# (default: the cores Slurm gave the task) are optional.
#SBATCH --job-name=glissade-stress
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
: "${EPISODES:?set EPISODES, the episode count of the whole sweep}"
: "${SEED:?set SEED, the seed of the sweep}"
: "${OUT:?set OUT, the directory for the reports of the shards}"
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=1-N}"
glissade=${GLISSADE:-build/bin/glissade}
shard="$SLURM_ARRAY_TASK_ID/${SLURM_ARRAY_TASK_COUNT:-$SLURM_ARRAY_TASK_MAX}"
args=(stress --episodes "$EPISODES" --seed "$SEED" --shard "$shard" --json
      --threads "${THREADS:-${SLURM_CPUS_PER_TASK:-1}}")
[ -z "${MODES:-}" ] || args+=(--modes "${MODES//:/,}")
[ -z "${EPISODE_S:-}" ] || args+=(--episode-s "$EPISODE_S")
# written under a temporary name and renamed: a preempted task leaves no half report to merge
# (the exit code is 1 when a guarded mode violated: the report is kept, the task marked failed)
set +e
"$glissade" "${args[@]}" > "$OUT/.shard-$SLURM_ARRAY_TASK_ID.json.part"
rc=$?
set -e
[ "$rc" -le 1 ] && mv "$OUT/.shard-$SLURM_ARRAY_TASK_ID.json.part" "$OUT/shard-$SLURM_ARRAY_TASK_ID.json"
exit "$rc"
