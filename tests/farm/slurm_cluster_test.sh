#!/bin/bash
# `inbetween farm` against a real Slurm: starts a one-machine cluster on
# localhost (munged, slurmctld and slurmd from Debian's packages, as root,
# without systemd, on private ports and a private munge socket), submits an
# episode of three tiny cuts whose folder names are hostile to shells,
# stops one task mid-training with `scancel --signal=TERM` and requeues it
# (`scontrol requeue`), sends another the time-limit warning (SIGUSR1) so it
# requeues itself, and checks that all three finish with 4(n-1)+1 frames,
# that both stopped ones continued from their checkpoints, and that nothing
# a name says ran.
# Stops the daemons it started (by their process ids) when it ends.
#
# Usage: slurm_cluster_test.sh /path/to/inbetween
# Exit: 0 passed, 1 failed, 77 skipped (Slurm or munge not installed, or not root).
# IB_KEEP_SLURM_TEST=1 keeps the work folder for a look afterwards.

set -u
set -o pipefail

IB=${1:?usage: slurm_cluster_test.sh /path/to/inbetween}
# A budget in time, not iterations, so the test takes as long on a fast
# machine as on a slow one and the stop always comes mid-training.
SECONDS_PER_CUT=${IB_SLURM_TEST_SECONDS:-30}
KILL_AT=${IB_SLURM_TEST_KILL_AT:-5}
DEADLINE=${IB_SLURM_TEST_TIMEOUT:-420}

skip() { echo "SKIP: $*"; exit 77; }
say() { printf '[%4ds] %s\n' "$SECONDS" "$*"; }

# munged and the daemons live in sbin, which a user's PATH may lack.
PATH=$PATH:/usr/sbin:/sbin

for tool in munged slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
    command -v "$tool" >/dev/null 2>&1 ||
        skip "'$tool' not found: install Debian's slurm-wlm and munge (apt-get install slurm-wlm munge) to run this test"
done
# slurmd starts jobs as their owner, which needs root; a cluster of a
# non-root user cannot be set up here.
[ "$(id -u)" = 0 ] || skip "starting slurmd needs root (this test runs a private cluster as root)"

IB=$(readlink -f -- "$IB")
[ -x "$IB" ] || { echo "FAIL: $IB is not executable"; exit 1; }

# Short: the munge socket's path must fit a sockaddr_un.
T=$(mktemp -d /tmp/ibslurm.XXXXXX) || exit 1
chmod 755 "$T"
PIDS=()
JOB=
failed=0

dump_logs() {
    for f in "$T"/log/*; do
        [ -f "$f" ] || continue
        echo "----- ${f##*/} (last 40 lines)"
        tail -n 40 -- "$f"
    done
    if [ -n "${ROOT:-}" ] && [ -d "$ROOT" ]; then
        for f in "$ROOT"/farm/slurm/* "$ROOT"/*/task.log "$ROOT"/*/status.json; do
            [ -f "$f" ] || continue
            echo "----- ${f#"$ROOT"/}"
            tail -n 30 -- "$f"
        done
    fi
}

cleanup() {
    local rc=$?
    [ -n "$JOB" ] && scancel --quiet -- "$JOB" >/dev/null 2>&1
    # Let a cancelled task end before its daemon goes.
    for _ in $(seq 40); do
        [ -z "$JOB" ] && break
        [ -z "$(squeue --noheader --jobs="$JOB" 2>/dev/null)" ] && break
        sleep 0.5
    done
    local i
    for ((i = ${#PIDS[@]} - 1; i >= 0; i--)); do
        kill -TERM "${PIDS[i]}" 2>/dev/null
    done
    for pid in "${PIDS[@]}"; do
        for _ in $(seq 50); do
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.1
        done
        kill -KILL "$pid" 2>/dev/null
        wait "$pid" 2>/dev/null
    done
    if [ "${IB_KEEP_SLURM_TEST:-0}" = 1 ]; then
        echo "kept $T"
    else
        rm -rf -- "$T"
    fi
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

fail() {
    echo "FAIL: $*"
    dump_logs
    exit 1
}

# --- the cluster -------------------------------------------------------
mkdir -p "$T/munge" "$T/state" "$T/spool" "$T/log" "$T/work"
chmod 700 "$T/munge"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none || fail "cannot write a munge key"
chmod 600 "$T/munge/munge.key"
munged --foreground --force --key-file="$T/munge/munge.key" --socket="$T/munge/socket" \
    --pid-file="$T/munge/munged.pid" --log-file="$T/log/munged.log" --seed-file="$T/munge/seed" \
    >"$T/log/munged.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 50); do [ -S "$T/munge/socket" ] && break; sleep 0.1; done
[ -S "$T/munge/socket" ] || fail "munged did not start"

HOST=$(hostname -s 2>/dev/null || uname -n)
HOST=${HOST%%.*}
PORT=$((20000 + $$ % 20000))
export SLURM_CONF="$T/slurm.conf"
cat >"$SLURM_CONF" <<EOF
# One machine, two CPU slots, root, no systemd and no cgroups.
ClusterName=ibtest
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge/socket
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=2
MpiDefault=none
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
KillWait=20
MinJobAge=600
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -f "$SLURM_CONF" >"$T/log/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D -f "$SLURM_CONF" -N "$HOST" >"$T/log/slurmd.out" 2>&1 &
PIDS+=($!)
state=
for _ in $(seq 120); do
    state=$(sinfo --noheader --Node --format=%T 2>/dev/null | head -n 1)
    [ "$state" = idle ] && break
    sleep 0.5
done
[ "$state" = idle ] || fail "the node did not become idle (state '$state')"
say "cluster up: node $HOST idle, 2 CPU slots"

# --- three tiny cuts with hostile names ----------------------------------
# 64×64 24-bit BMPs of a dark square moving right, written by bash alone.
# The pixels avoid byte 0 (a shell string cannot hold it), so a whole image
# is one printf; only the header's NULs go through printf escapes.
le32() { printf '\\x%02x\\x%02x\\x%02x\\x%02x' $(($1 & 255)) $((($1 >> 8) & 255)) $((($1 >> 16) & 255)) $((($1 >> 24) & 255)); }
run_of() { local out= i; for ((i = 0; i < $1; i++)); do out+=$2; done; printf '%s' "$out"; } # N copies of a byte
WHITE=$(run_of 192 $'\xff')
BMP_HEADER="BM$(le32 12342)$(le32 0)$(le32 54)$(le32 40)$(le32 64)$(le32 64)\\x01\\x00\\x18\\x00$(le32 0)$(le32 12288)$(le32 2835)$(le32 2835)$(le32 0)$(le32 0)"
write_bmp() { # FILE X: a 10×10 square at column X
    local x=$2 y dot body=
    dot="$(run_of $((x * 3)) $'\xff')$(run_of 30 $'\x01')$(run_of $(((64 - x - 10) * 3)) $'\xff')"
    for ((y = 0; y < 64; y++)); do
        if ((y >= 27 && y < 37)); then body+=$dot; else body+=$WHITE; fi
    done
    { printf "$BMP_HEADER"; printf '%s' "$body"; } >"$1"
}
NAMES=("カット 01 'a' \$(touch pwned)" "カット 02 \"b\" \`touch pwned\`" "cut 03; touch pwned & echo \$HOME")
CUTS=()
for c in 0 1 2; do
    dir="$T/cuts/${NAMES[c]}"
    mkdir -p -- "$dir"
    for i in 0 1 2 3; do
        write_bmp "$dir/000$((i + 1)).bmp" $((10 + 8 * i + 2 * c))
    done
    CUTS+=("$dir")
done
ROOT="$T/エピソード 'ep 1' \$(touch pwned-root)"

# --- submit --------------------------------------------------------------
cd -- "$T/work" || fail "no work folder"
# The quick preset: cuts of four line drawings would start from the
# shipped line-art model with the aligned preset and keep it untrained,
# and this test follows training through a kill and a resume.
out=$("$IB" farm submit "${CUTS[@]}" --out "$ROOT" --preset quick --minutes "$(awk -v s="$SECONDS_PER_CUT" 'BEGIN {print s / 60}')" --factor 4 \
    --cpus-per-job 1 --threads 1 --partition debug --time-limit 10 2>"$T/log/submit.err") ||
    fail "farm submit failed: $(cat "$T/log/submit.err")"
JOB=$(printf '%s\n' "$out" | tail -n 1)
[[ $JOB =~ ^[0-9]+$ ]] || fail "farm submit printed '$out', not a job id"
say "submitted job array $JOB (${SECONDS_PER_CUT}s of training per cut)"
grep -q -e pwned -e カット -- "$ROOT/farm/episode.sbatch" && fail "the batch script names a cut"

FOLDERS=()
for c in 1 2 3; do
    f=$(cd -- "$ROOT" && ls -d -- "000$c-"*/) || fail "no folder for cut $c"
    FOLDERS+=("$ROOT/${f%/}")
done

# The iteration of the last progress line of a train.jsonl (0 if none).
last_iteration() {
    grep -a '"event":"progress"' -- "$1/train.jsonl" 2>/dev/null | tail -n 1 |
        sed -n 's/.*"iteration":\([0-9]*\).*/\1/p' | grep . || echo 0
}
lt() { awk -v a="$1" -v b="$2" 'BEGIN {exit !(a + 0 < b + 0)}'; } # A < B for decimals
task_state() { squeue --noheader --array --jobs="$JOB" --format='%i %T' 2>/dev/null | awk -v id="${JOB}_$1" '$1 == id {print $2}'; }
json_field() { sed -n "s/.*\"$2\": *\"\\{0,1\\}\\([^,\"}]*\\).*/\\1/p" -- "$1" 2>/dev/null | head -n 1; }

# --- stop two tasks mid-training --------------------------------------------
# Task 1: SIGTERM (what scancel, preemption and an administrator's requeue
# send), then `scontrol requeue`. Task 2: SIGUSR1, the warning the script
# asks Slurm for before the time limit; the task requeues itself.
first=${FOLDERS[0]}
second=${FOLDERS[1]}
for _ in $(seq 600); do
    [ "$(last_iteration "$first")" -ge "$KILL_AT" ] && [ "$(last_iteration "$second")" -ge "$KILL_AT" ] && break
    [ "$SECONDS" -gt "$DEADLINE" ] && fail "tasks 1 and 2 did not reach iteration $KILL_AT"
    sleep 0.5
done
"$IB" farm status "$ROOT" >"$T/log/status-running.out" 2>&1 || fail "farm status failed: $(cat "$T/log/status-running.out")"
grep -q "training .*\[${JOB}_1 RUNNING $HOST\]" "$T/log/status-running.out" ||
    fail "farm status does not show task 1 training and running: $(cat "$T/log/status-running.out")"
it1=$(last_iteration "$first")
it2=$(last_iteration "$second")
# --batch: the task runs no job steps, so a signal must go to the batch
# shell, which is `inbetween farm run-task` itself (the script execs it).
scancel --batch --signal=TERM -- "${JOB}_1" || fail "scancel --signal=TERM failed"
scancel --batch --signal=USR1 -- "${JOB}_2" || fail "scancel --signal=USR1 failed"
say "sent SIGTERM to task 1 (at iteration $it1) and SIGUSR1 to task 2 (at iteration $it2)"
# Task 1 ends (it leaves the queue); task 2 goes back to PENDING by itself.
for _ in $(seq 120); do
    s1=$(task_state 1)
    s2=$(task_state 2)
    [ -z "$s1" ] && [ "$s2" = PENDING ] && break
    sleep 0.5
done
[ -z "$s1" ] || fail "task 1 is still '$s1' 60 s after SIGTERM"
[ "$s2" = PENDING ] || fail "task 2 did not requeue itself after SIGUSR1 (its state is '$s2')"
stopped=$(json_field "$first/status.json" state)
[ "$stopped" = interrupted ] || fail "task 1 recorded '$stopped' after SIGTERM, not 'interrupted'"
stopped=$(json_field "$second/status.json" state)
[ "$stopped" = requeued ] || fail "task 2 recorded '$stopped' after SIGUSR1, not 'requeued'"
checkpoints=()
for f in "$first" "$second"; do
    c=$(json_field "$f/status.json" iteration)
    [ "${c:-0}" -gt 0 ] || fail "${f##*/} left no checkpoint (iteration '$c')"
    lt "$(json_field "$f/status.json" trained_seconds)" $((SECONDS_PER_CUT - 2)) || fail "${f##*/} was not stopped mid-training"
    checkpoints+=("$c")
done
say "task 1 stopped at iteration ${checkpoints[0]}; task 2 checkpointed at ${checkpoints[1]} and requeued itself"
scontrol requeue "${JOB}_1" || fail "scontrol requeue failed"
# slurmd revoked task 1's credential when it was killed, and compares
# credentials by the second: a relaunch credential issued within the same
# second counts as revoked ("Job N already killed, do not launch batch
# job"), the relaunch exits 1 at once and the task never finishes. Let a
# second pass before releasing it.
sleep 1.5
# Slurm holds a requeued job for a while (BeginTime); release both now.
scontrol update JobId="${JOB}_1" StartTime=now >/dev/null 2>&1
scontrol update JobId="${JOB}_2" StartTime=now >/dev/null 2>&1
say "task 1 requeued"

# --- all three finish ------------------------------------------------------
while :; do
    done_count=0
    for f in "${FOLDERS[@]}"; do
        s=$(json_field "$f/status.json" state)
        [ "$s" = failed ] && fail "${f##*/} failed: $(json_field "$f/status.json" reason)"
        [ "$s" = generated ] && done_count=$((done_count + 1))
    done
    [ "$done_count" = 3 ] && break
    [ "$SECONDS" -gt "$DEADLINE" ] && fail "only $done_count of 3 cuts generated after ${SECONDS}s"
    sleep 1
done
say "all three cuts generated"

for f in "${FOLDERS[@]}"; do
    frames=$(find "$f/frames" -maxdepth 1 -name '*.png' | wc -l)
    [ "$frames" = 13 ] || fail "${f##*/} has $frames frames, not 4(4-1)+1 = 13"
    [ -f "$f/frames/frames.json" ] || fail "${f##*/} has no frames.json"
    [ "$(json_field "$f/status.json" frames)" = 13 ] || fail "${f##*/}: status.json does not say 13 frames"
    # The budget is for the cut: the stopped ones trained it once, not once per run.
    trained=$(json_field "$f/status.json" trained_seconds)
    lt "$trained" $((SECONDS_PER_CUT - 2)) && fail "${f##*/} trained only ${trained}s of its ${SECONDS_PER_CUT}s"
    lt $((SECONDS_PER_CUT + 15)) "$trained" && fail "${f##*/} trained ${trained}s, more than its ${SECONDS_PER_CUT}s"
done

# The stopped tasks resumed: the second start picked up the checkpoint, and
# the first progress after it continues from there, not from 0.
for k in 0 1; do
    f=${FOLDERS[k]}
    checkpoint=${checkpoints[k]}
    starts=$(grep -ac '"event":"task-start"' -- "$f/train.jsonl")
    [ "$starts" = 2 ] || fail "task $((k + 1)) started $starts times, expected 2 (once more after the requeue)"
    resumed=$(grep -a '"event":"task-start"' -- "$f/train.jsonl" | sed -n 2p | sed -n 's/.*"resume_iteration":\([0-9]*\).*/\1/p')
    [ "$resumed" = "$checkpoint" ] || fail "task $((k + 1)) resumed at iteration '$resumed', its checkpoint was at $checkpoint"
    next=$(awk '/"event":"task-start"/ {n++} n == 2 && /"event":"progress"/ {print; exit}' "$f/train.jsonl" |
        sed -n 's/.*"iteration":\([0-9]*\).*/\1/p')
    [ -n "$next" ] && [ "$next" -gt "$checkpoint" ] ||
        fail "after the requeue task $((k + 1)) trained from iteration '$next', not on from $checkpoint"
    [ "$(json_field "$f/status.json" restart_count)" -ge 1 ] || fail "task $((k + 1)) does not know it was restarted"
    grep -q "inbetween farm: task $((k + 1)) " -- "$ROOT/farm/slurm/${JOB}_$((k + 1)).out" ||
        fail "Slurm's output of task $((k + 1)) is not in farm/slurm/"
    say "task $((k + 1)) resumed at iteration $resumed (first progress after it: $next)"
done
n=$(grep -ac '"event":"task-start"' -- "${FOLDERS[2]}/train.jsonl")
[ "$n" = 1 ] || fail "task 3 started $n times"

# Each task wrote only into its own folder: no folder holds another's files.
for f in "${FOLDERS[@]}"; do
    extra=$(cd -- "$f" && ls -A | grep -v -x -e cut.json -e model.ibm -e model.ibm.prev -e train.jsonl \
        -e generate.jsonl -e task.log -e status.json -e frames -e cut.ibproj -e cut.ibproj.bak)
    [ -z "$extra" ] || fail "${f##*/} holds unexpected files: $extra"
done

"$IB" farm status "$ROOT" >"$T/log/status.out" 2>&1 || fail "farm status failed: $(cat "$T/log/status.out")"
[ "$(grep -c generated "$T/log/status.out")" -ge 3 ] || fail "farm status does not show three generated cuts: $(cat "$T/log/status.out")"
cat "$T/log/status.out"

# Nothing that a name says was run: no 'pwned' anywhere a shell could have made it.
hits=$(find "$T" / /root /tmp "${HOME:-/root}" -maxdepth 1 -name 'pwned*' 2>/dev/null; find "$T" -name 'pwned*' 2>/dev/null)
[ -z "$hits" ] || fail "a cut name was executed: $hits"

say "PASS"
exit 0
