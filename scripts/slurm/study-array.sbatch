#!/usr/bin/env bash
# A synthetic study split over a Slurm job array: task K of N runs shard K/N of the participants
# into a database of its own (one writer per database); `glissade merge` then joins them. A
# preempted or requeued task run again resumes its own database where it stopped. Submit from
# the repository (or set GLISSADE):
#
#   mkdir -p out/study
#   sbatch --array=1-8 --requeue --export=ALL,PROTOCOL=ch3-study,PARTICIPANTS=400,SEED=1,OUT=out/study \
#       scripts/slurm/study-array.sbatch
#   # when the array is done:
#   build/bin/glissade merge out/study/shard-*.sqlite --out out/study/study.sqlite
#
# PROTOCOL, PARTICIPANTS (the whole batch), SEED and OUT are required; TIMEOUT (per trial [s])
# and DECIMATION are optional.
#SBATCH --job-name=glissade-study
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
: "${PROTOCOL:?set PROTOCOL, a protocol name or file}"
: "${PARTICIPANTS:?set PARTICIPANTS, the whole batch}"
: "${SEED:?set SEED, the seed of the batch}"
: "${OUT:?set OUT, the directory for the databases of the shards}"
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=1-N}"
glissade=${GLISSADE:-build/bin/glissade}
shard="$SLURM_ARRAY_TASK_ID/${SLURM_ARRAY_TASK_COUNT:-$SLURM_ARRAY_TASK_MAX}"
args=(study "$PROTOCOL" --synthetic "$PARTICIPANTS" --seed "$SEED" --shard "$shard"
      --db "$OUT/shard-$SLURM_ARRAY_TASK_ID.sqlite")
[ -z "${TIMEOUT:-}" ] || args+=(--timeout "$TIMEOUT")
[ -z "${DECIMATION:-}" ] || args+=(--decimation "$DECIMATION")
exec "$glissade" "${args[@]}"
