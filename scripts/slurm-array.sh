#!/usr/bin/env bash
# Runs a match-batch manifest on a Slurm cluster: one array task per shard, then a collect step
# that starts when every task has ended (afterany: failed pairs are collected too, as "failed").
#
# usage (on the login node, from the repository root, after building):
#   scripts/slurm-array.sh MANIFEST DATA_ROOT OUTPUT SHARDS [match-batch options...] [-- sbatch options...]
# e.g.
#   scripts/slurm-array.sh configs/manifests/shrec07.yaml /data/shared out/shrec07 8 --set solver.path=lbfgs \
#       -- --partition=cpu --time=04:00:00
#
# What it submits:
#   1. an array job --array=0-(SHARDS-1) with --cpus-per-task (default 4): task i runs
#        match-batch --manifest MANIFEST --data-root DATA_ROOT --output OUTPUT \
#                    --shard $((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN))/$SLURM_ARRAY_TASK_COUNT
#      i.e. the pairs at manifest positions k with k mod SHARDS = i (shards are 0-based; subtracting
#      the array's first id keeps that true for --array=1-N too), each pair with
#      threads = CPUS_PER_TASK / JOBS_PER_TASK (a later --set threads=... in the options wins);
#   2. a collect job (--dependency=afterany:<array job>) running match-batch --collect-only, which
#      writes OUTPUT/collected.csv and OUTPUT/collected.md over the whole manifest.
# OUTPUT must be on a file system every node sees. A task that hits its time limit is sent SIGTERM:
# match-batch stops its running pair, which keeps its checkpoint; resubmitting the same command
# skips finished pairs and resumes the interrupted ones (a pair is locked while a task runs it, so
# overlapping resubmissions never run one pair twice at the same time).
# Environment: CPUS_PER_TASK (default 4), JOBS_PER_TASK (pairs at a time within a task, default 1),
# MEMORY_PER_TASK (default 8G), SBATCH (default sbatch: the submit command, which gets the job
# script on stdin and must print the job id as `sbatch --parsable` does), LIBMATCH_BUILD (the
# build folder holding bin/match-batch, default build/).
set -euo pipefail
if [[ $# -lt 4 || $1 == -h || $1 == --help ]]; then
  sed -n '2,27p' "$0" | sed 's/^# \{0,1\}//'
  [[ ${1-} == -h || ${1-} == --help ]] && exit 0 || exit 2
fi
manifest=$1 data_root=$2 output=$3 shards=$4
shift 4
batch_args=() sbatch_args=()
while [[ $# -gt 0 ]]; do
  if [[ $1 == -- ]]; then shift; sbatch_args=("$@"); break; fi
  batch_args+=("$1"); shift
done
[[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "slurm-array.sh: SHARDS must be a positive integer, got '$shards'" >&2; exit 2; }
[[ -f $manifest ]] || { echo "slurm-array.sh: manifest $manifest not found" >&2; exit 2; }
[[ -d $data_root ]] || { echo "slurm-array.sh: data root $data_root is not a directory" >&2; exit 2; }

repo=$(cd "$(dirname "$0")/.." && pwd)
build=${LIBMATCH_BUILD:-$repo/build}
batch="$(cd "$build" 2>/dev/null && pwd)/bin/match-batch"
[[ -x $batch ]] || { echo "slurm-array.sh: $batch not built (scripts/build.sh)" >&2; exit 2; }
# Absolute paths: the jobs may start in another directory.
manifest=$(realpath "$manifest"); data_root=$(realpath "$data_root")
mkdir -p "$output/slurm"; output=$(realpath "$output")
SBATCH=${SBATCH:-sbatch}
cpus=${CPUS_PER_TASK:-4}
jobs=${JOBS_PER_TASK:-1}

quoted_args=$(printf ' %q' "${batch_args[@]+"${batch_args[@]}"}")
array_script="#!/usr/bin/env bash
set -euo pipefail
shard=\$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN))/\$SLURM_ARRAY_TASK_COUNT
threads=\$(( \${SLURM_CPUS_PER_TASK:-1} / $jobs )); (( threads >= 1 )) || threads=1
echo \"shard \$shard on \$(hostname), \${SLURM_CPUS_PER_TASK:-1} CPUs, \$threads threads per pair\"
exec $(printf '%q' "$batch") --manifest $(printf '%q' "$manifest") --data-root $(printf '%q' "$data_root") \\
  --output $(printf '%q' "$output") --jobs $jobs --shard \"\$shard\" --set threads=\$threads$quoted_args"
array_id=$(printf '%s\n' "$array_script" | $SBATCH --parsable --job-name=match-batch \
  --array=0-$((shards - 1)) --cpus-per-task="$cpus" --mem="${MEMORY_PER_TASK:-8G}" \
  --output="$output/slurm/shard-%a.out" ${sbatch_args[@]+"${sbatch_args[@]}"})
array_id=${array_id%%;*}  # --parsable prints "id" or "id;cluster"

collect_script="#!/usr/bin/env bash
exec $(printf '%q' "$batch") --manifest $(printf '%q' "$manifest") --output $(printf '%q' "$output") --collect-only"
collect_id=$(printf '%s\n' "$collect_script" | $SBATCH --parsable --job-name=match-batch-collect \
  --dependency="afterany:$array_id" --cpus-per-task=1 --mem=1G --output="$output/slurm/collect.out" \
  ${sbatch_args[@]+"${sbatch_args[@]}"})
echo "submitted array job $array_id ($shards shards) and collect job ${collect_id%%;*}; results in $output/"
