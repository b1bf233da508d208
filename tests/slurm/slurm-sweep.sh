#!/usr/bin/env bash
# CTest `slurm_sweep` (label slurm): the emitted sweep on a REAL single-node Slurm cluster.
# Starts munged, slurmctld and slurmd on localhost with their own state folder, socket, ports
# and config (../shared/slurm-notes.md has the verified configuration), submits
# DIR/sweep.sbatch with sbatch, waits for the array, runs lpctl sweep-merge and compares
# sweep.csv with a local `lpctl sweep` of the same grid (every column but the timing ones).
# Stops exactly the daemons it started, by the PIDs from their pid files, also on failure.
#   usage: slurm-sweep.sh LPCTL WORKDIR
# Exit 77 (CTest SKIP_RETURN_CODE) with the reason when Slurm/munge are absent or not root.
set -uo pipefail
lpctl=$1
work=$2
skip() { echo "SKIPPED: $*"; exit 77; }

for cmd in slurmctld slurmd sbatch squeue scontrol munged munge unmunge setpriv; do
  command -v "$cmd" >/dev/null 2>&1 ||
    skip "'$cmd' is not installed (scripts/setup.sh installs slurmctld slurmd slurm-client munge)"
done
[ "$(id -u)" -eq 0 ] || skip "needs root (slurmd launches jobs as root; SlurmUser=root)"
id munge >/dev/null 2>&1 || skip "no 'munge' user (the munge package creates it)"
[ -r /etc/munge/munge.key ] || skip "/etc/munge/munge.key is missing (mungekey --create)"
# slurmd 22.05 initialises its cgroup plugin at start and exits without a cgroup filesystem
# (seen in a bare chroot: "No filesystem mounted on /sys/fs/cgroup"); a real machine has one.
awk '$2 == "/sys/fs/cgroup" {found = 1} END {exit !found}' /proc/mounts ||
  skip "no cgroup filesystem mounted at /sys/fs/cgroup (slurmd cannot start without one, e.g. in a chroot)"

rm -rf "$work"
mkdir -p "$work"
state=$(mktemp -d /tmp/lpctl-slurm.XXXXXX)
chmod 0755 "$state"
install -d -o munge -g munge -m 0755 "$state/munge"  # munged: socket dir a+x, not group/other writable
mkdir -p "$state/spool/slurmctld" "$state/spool/slurmd" "$state/log"

started_pids=()
stop_daemons() {
  # Running jobs first (their slurmstepd would outlive slurmd), then slurmd, slurmctld, munged.
  if [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ]; then
    scancel --quiet -u root >/dev/null 2>&1 || true
  fi
  for pidfile in "$state/slurmd.pid" "$state/slurmctld.pid" "$state/munge/munged.pid"; do
    [ -f "$pidfile" ] || continue
    pid=$(cat "$pidfile" 2>/dev/null)
    [ -n "$pid" ] || continue
    local name
    name=$(basename "$pidfile" .pid)
    # Only a live process of that daemon's name (a reused PID is someone else's).
    if [ "$(cat /proc/"$pid"/comm 2>/dev/null)" = "$name" ]; then
      kill "$pid" 2>/dev/null
      for _ in $(seq 50); do
        st=$(awk '{print $3}' /proc/"$pid"/stat 2>/dev/null)
        { [ -z "$st" ] || [ "$st" = Z ]; } && break
        sleep 0.1
      done
      st=$(awk '{print $3}' /proc/"$pid"/stat 2>/dev/null)
      if [ -n "$st" ] && [ "$st" != Z ]; then kill -9 "$pid" 2>/dev/null; fi
      echo "stopped $name (pid $pid)"
    fi
  done
  rm -rf "$state"
}
trap stop_daemons EXIT
trap 'exit 1' INT TERM

fail() {
  echo "FAILED: $*"
  for f in "$state"/log/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -20 "$f"; }; done
  exit 1
}

# munged as the munge user with its own socket, pid, seed and log (pitfall 1).
setpriv --reuid=munge --regid=munge --init-groups /usr/sbin/munged \
  --socket="$state/munge/munge.socket" --pid-file="$state/munge/munged.pid" \
  --seed-file="$state/munge/munged.seed" --log-file="$state/munge/munged.log" ||
  fail "munged did not start ($(tail -3 "$state/munge/munged.log" 2>/dev/null))"
for _ in $(seq 50); do [ -S "$state/munge/munge.socket" ] && break; sleep 0.1; done
munge -S "$state/munge/munge.socket" -n | unmunge -S "$state/munge/munge.socket" >/dev/null ||
  fail "munge credential round trip failed"

host=$(hostname -s)
# Two free ports (own ports: a system Slurm on 6817/6818 is left alone).
port_free() { ! (exec 3<>/dev/tcp/127.0.0.1/"$1") 2>/dev/null; }
base=$(( 20000 + ($$ % 5000) * 2 ))
while ! port_free "$base" || ! port_free $((base + 1)); do base=$((base + 2)); done
hw=$(slurmd -C | head -1 | sed 's/^NodeName=[^ ]* //')
export SLURM_CONF="$state/slurm.conf"
cat > "$SLURM_CONF" <<CONF
ClusterName=lpctltest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$state/munge/munge.socket
StateSaveLocation=$state/spool/slurmctld
SlurmdSpoolDir=$state/spool/slurmd
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$state/log/jobcomp.log
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
NodeName=$host NodeAddr=127.0.0.1 $hw State=UNKNOWN
PartitionName=lpctltest Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -c -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for _ in $(seq 100); do
  sinfo -h -o %t 2>/dev/null | grep -qx idle && break
  sleep 0.1
done
sinfo -h -o %t | grep -qx idle || fail "the node did not become idle ($(sinfo -h 2>&1))"
echo "cluster up: $(sinfo -h -o '%P %t %c')"

# The same small grid locally and as a job array (2 points per task, at most 2 tasks at once).
grid=(mass --vary umax=2:8:2 --vary dt=0.001,0.002 --duration 0.5)
"$lpctl" sweep "${grid[@]}" --jobs 2 --out "$work/local" || fail "local sweep failed"
"$lpctl" sweep "${grid[@]}" --chunk 2 --array-throttle 2 --time-limit 2 \
  --emit slurm "$work/slurm" || fail "emit failed"
job=$(sbatch --parsable "$work/slurm/sweep.sbatch") || fail "sbatch failed"
job=${job%%;*}
echo "submitted job array $job"
for _ in $(seq 1200); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.1
done
[ -z "$(squeue -h -j "$job" 2>/dev/null)" ] || fail "job $job still queued after 120 s"
scontrol -o show job "$job" | grep -o 'JobState=[A-Z]* .*ExitCode=[0-9:]*' | sed 's/ .* / /' || true
bad=$(scontrol -o show job "$job" | grep -v 'JobState=COMPLETED' || true)
[ -z "$bad" ] || fail "array tasks did not complete: $bad"
"$lpctl" sweep-merge "$work/slurm" || fail "sweep-merge failed"

# Every column but lp_median_us and lp_max_us must be equal.
strip() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i != "lp_median_us" && $i != "lp_max_us") keep[i] = 1 }
           { line = ""; for (i = 1; i <= NF; i++) if (i in keep) line = line (line == "" ? "" : ",") $i; print line }' "$1"
}
if ! diff <(strip "$work/local/sweep.csv") <(strip "$work/slurm/sweep.csv"); then
  fail "Slurm sweep.csv differs from the local one"
fi
rows=$(($(wc -l < "$work/slurm/sweep.csv") - 1))
[ "$rows" -eq 8 ] || fail "expected 8 rows, got $rows"
ls "$work/slurm/logs"/task-*.out >/dev/null || fail "no task logs in $work/slurm/logs"
echo "PASSED: $rows points through Slurm job $job equal the local sweep (timing columns aside)"
