#!/usr/bin/env bash
# Runs a command under a throw-away single-node Slurm cluster on this machine
# (Debian 12: apt-get install slurm-wlm munge), to show that the pipeline's
# LAUNCH prefix works with a real scheduler (docs/pipelines.md):
#
#   scripts/slurm-local.sh make -f Makefile.experiments -j2 LAUNCH='srun -n1 --quiet' quick-fig5a
#
# Writes a munge key and a slurm.conf under a fresh temporary folder, starts
# munged, slurmctld and slurmd with them (as the current user; nothing under
# /etc is touched), waits for the node to be idle, runs the command with
# SLURM_CONF pointing there, prints the scheduler's accounting of the jobs it
# ran, and stops the three daemons by their pid files on exit. Without a
# command it runs `srun -n1 hostname`. SLURM_LOCAL_KEEP=1 keeps the folder.
set -euo pipefail

for program in munged slurmctld slurmd srun sinfo; do
  command -v "$program" > /dev/null || { echo "slurm-local: $program not found (apt-get install slurm-wlm munge)" >&2; exit 2; }
done
[ $# -gt 0 ] || set -- srun -n1 hostname

folder=$(mktemp -d /tmp/touchgrasp-slurm.XXXXXX)
chmod 755 "$folder"
host=$(hostname -s)
cpus=$(nproc)
user=$(id -un)

stop() {
  for name in slurmd slurmctld munged; do
    if [ -s "$folder/$name.pid" ]; then
      pid=$(cat "$folder/$name.pid")
      kill "$pid" 2> /dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    fi
  done
  if [ "${SLURM_LOCAL_KEEP:-0}" = 1 ]; then echo "slurm-local: kept $folder" >&2; else rm -rf "$folder"; fi
}
trap stop EXIT

mkdir -p "$folder/state" "$folder/spool" "$folder/munge"
chmod 700 "$folder/munge"
dd if=/dev/urandom of="$folder/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$folder/munge/munge.key"
munged --force --key-file="$folder/munge/munge.key" --socket="$folder/munge/munge.socket" \
  --pid-file="$folder/munged.pid" --log-file="$folder/munged.log" --seed-file="$folder/munge/munge.seed"

cat > "$folder/slurm.conf" <<CONF
ClusterName=touchgrasp-local
SlurmctldHost=$host
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$folder/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$folder/state
SlurmdSpoolDir=$folder/spool
SlurmctldPidFile=$folder/slurmctld.pid
SlurmdPidFile=$folder/slurmd.pid
SlurmctldLogFile=$folder/slurmctld.log
SlurmdLogFile=$folder/slurmd.log
SlurmctldPort=${SLURM_LOCAL_CTLD_PORT:-16817}
SlurmdPort=${SLURM_LOCAL_SLURMD_PORT:-16818}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$folder/jobcomp.txt
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$folder/slurm.conf"

slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do
  state=$(sinfo -h -N -o '%T' 2> /dev/null | head -1 || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
if [ "$state" != idle ]; then
  echo "slurm-local: the node did not become idle (state '$state'); logs in $folder" >&2
  SLURM_LOCAL_KEEP=1
  exit 1
fi
echo "slurm-local: cluster up ($host, $cpus CPUs, SLURM_CONF=$SLURM_CONF)" >&2
start=$(date +%s)
status=0
"$@" || status=$?
echo "slurm-local: command exited $status after $(( $(date +%s) - start )) s" >&2
if [ -s "$folder/jobcomp.txt" ]; then
  echo "slurm-local: jobs run by the scheduler: $(wc -l < "$folder/jobcomp.txt")" >&2
  cut -d' ' -f1-3,5,9 "$folder/jobcomp.txt" | head -40 >&2
fi
exit "$status"
