#!/usr/bin/env bash
# A real Slurm run of scripts/cluster (ctest cluster.slurm, label `cluster`):
# a one-node cluster on localhost (munged, slurmctld, slurmd with a config
# generated in a temporary folder), an 8-tile render submitted as the job
# array plus the dependent stitch job (slurm_submit.sh), waited for (bounded),
# and the stitched image compared byte for byte with a one-process render.
# Every daemon it starts is stopped by its pid and the folder removed, pass
# or fail. Where Slurm cannot be installed or its daemons cannot start (no
# root, no network namespace), it says why and exits 77: ctest's SKIPPED,
# never a pass.
#
#   slurm_local_test.sh SMOOTHRT_BINARY SOURCE_DIR
set -uo pipefail
smoothrt=${1:?the smoothrt binary}
source_dir=${2:?the source folder}
readonly SKIP=77 TILES=8 WAIT_S=${SLURM_TEST_WAIT_S:-300}

skip() { echo "SKIPPED: $*"; exit $SKIP; }
fail() { echo "FAILED: $*"; exit 1; }

# --- Slurm and munge, installed if missing ------------------------------------
need=()
for tool in munged slurmctld slurmd sbatch; do command -v "$tool" > /dev/null || need=(slurm-wlm munge); done
if [ ${#need[@]} -gt 0 ]; then
  [ "$(id -u)" -eq 0 ] || skip "slurm-wlm and munge are not installed and this is not root"
  echo "installing ${need[*]}"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}" \
    > /dev/null 2>&1 || skip "apt-get install ${need[*]} failed"
fi
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root to start jobs"

tmp=$(mktemp -d /tmp/smoothrt_slurm.XXXXXX)
chmod 0700 "$tmp"
pids=()
jobs_submitted=()
cleanup() {
  local rc=$?
  if [ ${#jobs_submitted[@]} -gt 0 ]; then scancel "${jobs_submitted[@]}" 2> /dev/null; fi
  # Newest first: slurmd, slurmctld, munged.
  for ((i = ${#pids[@]} - 1; i >= 0; --i)); do kill "${pids[i]}" 2> /dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null
    wait "$pid" 2> /dev/null
  done
  rm -rf "$tmp"
  exit $rc
}
trap cleanup EXIT
trap 'exit 1' INT TERM

logs() { for f in "$tmp"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 15 "$f"; }; done; }
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

# --- munged -------------------------------------------------------------------
dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 0400 "$tmp/munge.key"
munged --foreground --force --key-file="$tmp/munge.key" --socket="$tmp/munge.sock" \
  --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge.seed" \
  > "$tmp/munged.out.log" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$tmp/munge.sock" ] && break; sleep 0.1; done
[ -S "$tmp/munge.sock" ] || { logs; skip "munged did not start"; }

# --- slurmctld and slurmd -----------------------------------------------------
node=$(hostname -s)
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/parts"
export SLURM_CONF="$tmp/slurm.conf"
cat > "$SLURM_CONF" << CONF
ClusterName=smoothrt-test
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.sock
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MinJobAge=600
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -c -f "$SLURM_CONF" > "$tmp/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$tmp/slurmd.out.log" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 60); do
  state=$(sinfo -h -n "$node" -o %T 2> /dev/null | head -n 1)
  [ "$state" = "idle" ] && break
  sleep 1
done
[ "$state" = "idle" ] || { logs; skip "the one-node cluster did not come up (node state '$state')"; }
echo "cluster up: node $node idle"

# --- the render, split and joined --------------------------------------------
render_args=(--backend cpu --width 64 --height 48 --level 2)
cd "$tmp"
submitted=$(SMOOTHRT="$smoothrt" "$source_dir/scripts/cluster/slurm_submit.sh" \
  "$TILES" "$tmp/parts" "$tmp/stitched.png" -- "${render_args[@]}") || fail "submission failed"
echo "$submitted"
array=$(sed -n 's/^render array: \([0-9]*\) .*/\1/p' <<< "$submitted")
stitch=$(sed -n 's/.*stitch: \([0-9]*\)$/\1/p' <<< "$submitted")
[ -n "$array" ] && [ -n "$stitch" ] || fail "no job ids in '$submitted'"
jobs_submitted=("$array" "$stitch")

deadline=$((SECONDS + WAIT_S))
while [ -n "$(squeue -h -j "$array,$stitch" 2> /dev/null)" ]; do
  [ $SECONDS -lt $deadline ] || { squeue; logs; fail "the jobs did not finish within $WAIT_S s"; }
  sleep 1
done
job_state() { scontrol -o show job "$1" | tr ' ' '\n' | sed -n 's/^JobState=//p' | sort -u | tr '\n' ' '; }
echo "array: $(job_state "$array")  stitch: $(job_state "$stitch")"
[ "$(job_state "$array")" = "COMPLETED " ] || { cat smoothrt-*.log; fail "array tasks did not all complete"; }
[ "$(job_state "$stitch")" = "COMPLETED " ] || { cat smoothrt-*.log; fail "the stitch job did not complete"; }
tasks=$(scontrol -o show job "$array" | grep -c .)
[ "$tasks" -eq "$TILES" ] || fail "$tasks array tasks, not $TILES"

"$smoothrt" render "${render_args[@]}" --quiet -o "$tmp/whole.png" || fail "one-process render failed"
cmp "$tmp/whole.png" "$tmp/stitched.png" || fail "the stitched image differs from the one-process render"
echo "PASSED: $TILES Slurm array tasks stitched to the one-process bytes"
