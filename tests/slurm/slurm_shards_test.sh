#!/usr/bin/env bash
# A real single-node Slurm on this machine (munge, slurmctld and slurmd on localhost, with a
# configuration in a temporary directory and ports of its own; the machine's Slurm setup, if
# any, is untouched), a 4-task job array of scripts/slurm/stress-array.sbatch and one of
# study-array.sbatch, and the merged results checked against the unsharded runs. Needs root
# (the daemons) and Debian's slurmctld, slurmd, slurm-client and munge, installed if missing.
# ctest label "slurm" (ctest --preset slurm): not part of the default suite.
#   slurm_shards_test.sh GLISSADE_BINARY SOURCE_DIR
set -euo pipefail
glissade=$(readlink -f "$1")
src=$(readlink -f "$2")
fail() { echo "slurm_shards_test: $*" >&2; exit 1; }

if [ "$(id -u)" -ne 0 ]; then fail "needs root, to start munged, slurmctld and slurmd"; fi
if ! command -v slurmctld > /dev/null || ! command -v slurmd > /dev/null ||
   ! command -v sbatch > /dev/null || ! command -v munged > /dev/null; then
  echo "slurm_shards_test: installing slurmctld slurmd slurm-client munge"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
    slurmctld slurmd slurm-client munge > /dev/null
fi

t=$(mktemp -d /tmp/glissade-slurm.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done
  sleep 1
  for p in "${pids[@]}"; do kill -9 "$p" 2> /dev/null || true; done
  if [ "${KEEP:-0}" = 1 ]; then echo "slurm_shards_test: kept $t"; else rm -rf "$t"; fi
}
trap cleanup EXIT

# munge, on a socket of its own
dd if=/dev/urandom of="$t/munge.key" bs=1024 count=1 status=none
chmod 400 "$t/munge.key"
munged --force --key-file="$t/munge.key" --socket="$t/munge.socket" --pid-file="$t/munged.pid" \
  --log-file="$t/munged.log" --seed-file="$t/munge.seed" --foreground > "$t/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$t/munge.socket" ] && break; sleep 0.1; done
[ -S "$t/munge.socket" ] || fail "munged did not start: $(cat "$t/munged.log" 2> /dev/null)"

# one node, this machine, on free ports
host=$(hostname -s)
port=$(( 20000 + RANDOM % 20000 ))
cpus=$(nproc)
mkdir -p "$t/state" "$t/spool" "$t/out"
cat > "$t/slurm.conf" <<CONF
ClusterName=glissade-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$(( port + 1 ))
AuthType=auth/munge
AuthInfo=socket=$t/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/slurmctld.log
SlurmdLogFile=$t/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$t/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" > "$t/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" > "$t/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  sinfo -h -o '%t' 2> /dev/null | grep -q idle && break
  sleep 0.2
done
sinfo -h -o '%t' 2> /dev/null | grep -q idle ||
  fail "the node did not come up: $(tail -n 5 "$t/slurmctld.log" "$t/slurmd.log" 2> /dev/null)"
echo "slurm_shards_test: Slurm up ($(sinfo -V)), node $host with $cpus CPUs"

# the sweep: 4 shards through the job array, merged, against one unsharded run
sweep=(EPISODES=24 SEED=11 MODES=tr-tr:vsd:off EPISODE_S=0.3 THREADS=1)
export_list="ALL,GLISSADE=$glissade,OUT=$t/out,$(IFS=,; echo "${sweep[*]}")"
(cd "$t" && sbatch --wait --array=1-4 --export="$export_list" "$src/scripts/slurm/stress-array.sbatch") > "$t/sbatch.out" ||
  fail "the sweep's job array failed: $(cat "$t/sbatch.out" "$t"/slurm-*.out 2> /dev/null | tail -n 20)"
ls "$t"/out/shard-{1,2,3,4}.json > /dev/null || fail "missing shard reports: $(ls "$t/out")"
"$glissade" stress --merge "$t"/out/shard-*.json --json > "$t/merged.json" || [ $? -eq 1 ]
"$glissade" stress --episodes 24 --seed 11 --modes tr-tr,vsd,off --episode-s 0.3 --threads 1 --json \
  > "$t/whole.json" || [ $? -eq 1 ]
python3 - "$t/merged.json" "$t/whole.json" <<'PY' || fail "the merged sweep differs from the unsharded one"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for r in (a, b):
    r["sweep"].pop("wall_s")
if a != b:
    print("merged:", json.dumps(a, sort_keys=True)[:2000], "\nwhole: ", json.dumps(b, sort_keys=True)[:2000])
    sys.exit(1)
assert a["sweep"]["episodes"] == 24 and a["sweep"]["first_episode"] == 0
print("slurm_shards_test: sweep: 4 shards merged = the unsharded sweep (%d ticks of tr-tr)" % a["modes"]["tr-tr"]["ticks"])
PY

# the study: 4 shards of 5 participants, merged, against one unsharded database
study=(PROTOCOL=ch1-study PARTICIPANTS=5 SEED=3 TIMEOUT=30)
(cd "$t" && sbatch --wait --array=1-4 --export="ALL,GLISSADE=$glissade,OUT=$t/out,$(IFS=,; echo "${study[*]}")" \
   "$src/scripts/slurm/study-array.sbatch") > "$t/sbatch-study.out" ||
  fail "the study's job array failed: $(cat "$t/sbatch-study.out" "$t"/slurm-*.out 2> /dev/null | tail -n 20)"
"$glissade" merge "$t"/out/shard-{1,2,3,4}.sqlite --out "$t/merged.sqlite" > /dev/null
"$glissade" study ch1-study --synthetic 5 --seed 3 --timeout 30 --db "$t/whole.sqlite" > /dev/null 2>&1
python3 - "$t/merged.sqlite" "$t/whole.sqlite" <<'PY' || fail "the merged study differs from the unsharded one"
import sqlite3, sys
def content(path):
    c = sqlite3.connect("file:" + path + "?mode=ro", uri=True)
    trial = {r[0]: r[1:] for r in c.execute("SELECT t.id, s.participant_id, t.ordinal, t.state, "
                                            "t.started_sim FROM trials t JOIN sessions s ON s.id = t.session_id")}
    session = {r[0]: r[1] for r in c.execute("SELECT id, participant_id FROM sessions")}
    ref = {"trial_id": trial, "replaces_trial_id": trial, "session_id": session}
    out = {}
    for table in ["participants", "sessions", "trials", "target_times", "events", "answers", "samples"]:
        cols = [r[1] for r in c.execute("PRAGMA table_info(%s)" % table)]
        keep = [x for x in cols if not x.endswith("_utc") and x != "id"]
        out[table] = sorted((tuple(ref[k].get(v, v) if k in ref else v for k, v in zip(keep, r))
                             for r in c.execute("SELECT %s FROM %s" % (",".join(keep), table))), key=repr)
    return out
a, b = content(sys.argv[1]), content(sys.argv[2])
for table in a:
    if a[table] != b[table]:
        print("table %s differs: %d rows merged, %d unsharded" % (table, len(a[table]), len(b[table])))
        sys.exit(1)
print("slurm_shards_test: study: 4 shards merged = the unsharded study (%d participants, %d samples)"
      % (len(a["participants"]), len(a["samples"])))
PY
echo "slurm_shards_test: passed"
