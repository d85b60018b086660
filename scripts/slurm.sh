#!/usr/bin/env bash
# A single-node Slurm on this machine, for running sharded studies (docs/tradeoff.md) and the
# test of label `slurm`:
#   scripts/slurm.sh start  [STATE]   install what is missing, write the config, start the daemons
#   scripts/slurm.sh status [STATE]   the daemons' pids and sinfo's view of the node
#   scripts/slurm.sh stop   [STATE]   stop them by the pids in their pid files
#   scripts/slurm.sh check             exit 0 if this user can run the cluster (root or sudo -n)
# STATE (default $PAYLOAD_SLURM_STATE, else /tmp/payload-slurm) holds the munge key, slurm.conf,
# spool, logs and pid files. Clients find the cluster by SLURM_CONF=STATE/slurm.conf (printed by
# start). Debian 12 packages slurmctld, slurmd, slurm-client and munge are installed with apt
# (as root, or through sudo) like scripts/deps.sh does. The daemons are started directly, not by
# systemd: munged as the munge user, slurmctld and slurmd as root (SlurmUser=root).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
action="${1:-}"
state="${2:-${PAYLOAD_SLURM_STATE:-/tmp/payload-slurm}}"
ready_timeout="${PAYLOAD_SLURM_TIMEOUT:-60}"  # s: munged socket, then the node idle in sinfo

say() { echo "slurm.sh: $*" >&2; }
die() { say "$*"; exit 1; }

as_root=()
can_run() {  # root, or a user with password-less sudo
  if [ "$(id -u)" -eq 0 ]; then return 0; fi
  command -v sudo > /dev/null 2>&1 && sudo -n true 2> /dev/null && { as_root=(sudo -n); return 0; }
  return 1
}

pid_of() {  # FILE: the pid in it when that process is alive
  local f="$1" p
  [ -s "$f" ] || return 1
  p="$("${as_root[@]}" cat "$f" 2> /dev/null)" || return 1
  [[ "$p" =~ ^[0-9]+$ ]] && "${as_root[@]}" kill -0 "$p" 2> /dev/null && echo "$p"
}

wait_for() {  # SECONDS WHAT COMMAND...: polls COMMAND every 0.25 s until it succeeds
  local seconds="$1" what="$2" n=0
  shift 2
  while ! "$@" > /dev/null 2>&1; do
    n=$((n + 1))
    [ "$n" -le $((seconds * 4)) ] || return 1
    sleep 0.25
  done
  say "$what after $((n / 4)) s"
}

node_idle() { sinfo -h -N -o '%T' 2> /dev/null | grep -qx 'idle'; }

write_config() {
  local host cpus
  host="$(hostname -s)"
  cpus="$(nproc)"
  # munged: its key, seed, pid and log private to it; its socket in a folder all may enter.
  "${as_root[@]}" mkdir -p "$state/munge" "$state/munge-socket" "$state/ctld" "$state/spool"
  "${as_root[@]}" chown munge:munge "$state/munge" "$state/munge-socket"
  "${as_root[@]}" chmod 0700 "$state/munge"
  "${as_root[@]}" chmod 0755 "$state/munge-socket"
  # munged refuses a folder others can write to: STATE itself 0755.
  "${as_root[@]}" chmod 0755 "$state"
  if ! "${as_root[@]}" test -s "$state/munge/munge.key"; then
    "${as_root[@]}" su -s /bin/sh munge -c "mungekey -c -f -k '$state/munge/munge.key'"
  fi
  # The settings checked on a 2-core Debian 12 machine (no cgroup plugin: the sandbox may not
  # allow one); ports off the defaults so a system Slurm on 6817/6818 is left alone; the node at
  # 127.0.0.1, so the host name need not resolve.
  "${as_root[@]}" tee "$state/slurm.conf" > /dev/null << EOF
ClusterName=payload
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=${PAYLOAD_SLURMCTLD_PORT:-16817}
SlurmdPort=${PAYLOAD_SLURMD_PORT:-16818}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$state/munge-socket/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
ReturnToService=2
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

start() {
  can_run || die "needs root or password-less sudo (it installs packages and starts daemons as root)"
  # shellcheck source=SCRIPTDIR/lib/debian-packages.sh
  . "$here/scripts/lib/debian-packages.sh"
  # apt's progress to stderr: stdout is the export line the caller evaluates.
  install_debian_packages slurm slurmctld slurmd slurm-client munge >&2
  "${as_root[@]}" mkdir -p "$state"
  write_config
  export SLURM_CONF="$state/slurm.conf"
  local sock="$state/munge-socket/munge.socket"
  if ! pid_of "$state/munge/munged.pid" > /dev/null; then
    "${as_root[@]}" su -s /bin/sh munge -c "/usr/sbin/munged --socket='$sock' --key-file='$state/munge/munge.key' \
      --pid-file='$state/munge/munged.pid' --log-file='$state/munge/munged.log' --seed-file='$state/munge/munged.seed'" ||
      die "munged did not start (its log: $state/munge/munged.log)"
  fi
  wait_for "$ready_timeout" "munged answers" sh -c "munge -n -S '$sock' | unmunge -S '$sock'" ||
    die "munged does not answer on $sock within $ready_timeout s (its log: $state/munge/munged.log)"
  if ! pid_of "$state/slurmctld.pid" > /dev/null; then
    "${as_root[@]}" env SLURM_CONF="$SLURM_CONF" /usr/sbin/slurmctld -c ||
      die "slurmctld did not start (its log: $state/slurmctld.log)"
  fi
  if ! pid_of "$state/slurmd.pid" > /dev/null; then
    "${as_root[@]}" env SLURM_CONF="$SLURM_CONF" /usr/sbin/slurmd ||
      die "slurmd did not start (its log: $state/slurmd.log)"
  fi
  if ! wait_for "$ready_timeout" "node $(hostname -s) idle" node_idle; then
    sinfo -N 2>&1 | sed 's/^/  sinfo: /' >&2 || true
    "${as_root[@]}" tail -n 5 "$state/slurmctld.log" "$state/slurmd.log" 2>&1 | sed 's/^/  /' >&2 || true
    die "the node is not idle within $ready_timeout s (logs in $state); stop with: $0 stop $state"
  fi
  echo "export SLURM_CONF=$SLURM_CONF"
}

stop_one() {  # NAME PIDFILE: TERM, then KILL after 10 s
  local name="$1" file="$2" pid n=0
  pid="$(pid_of "$file")" || { say "$name not running"; return 0; }
  "${as_root[@]}" kill -TERM "$pid" 2> /dev/null || true
  while "${as_root[@]}" kill -0 "$pid" 2> /dev/null; do
    n=$((n + 1))
    if [ "$n" -ge 40 ]; then
      say "$name (pid $pid) ignores TERM; KILL"
      "${as_root[@]}" kill -KILL "$pid" 2> /dev/null || true
      break
    fi
    sleep 0.25
  done
  say "stopped $name (pid $pid)"
}

stop() {
  can_run || die "needs root or password-less sudo"
  [ -d "$state" ] || { say "no state folder $state: nothing to stop"; return 0; }
  stop_one slurmd "$state/slurmd.pid"
  stop_one slurmctld "$state/slurmctld.pid"
  stop_one munged "$state/munge/munged.pid"
}

status() {
  local name file pid
  for name in munged slurmctld slurmd; do
    file="$state/$name.pid"
    [ "$name" = munged ] && file="$state/munge/munged.pid"
    if pid="$(pid_of "$file")"; then echo "$name: running (pid $pid)"; else echo "$name: not running"; fi
  done
  if [ -f "$state/slurm.conf" ] && command -v sinfo > /dev/null 2>&1; then
    SLURM_CONF="$state/slurm.conf" sinfo -N 2>&1 || true
  fi
}

case "$action" in
  start) start ;;
  stop) stop ;;
  status) can_run || true; status ;;
  check) can_run ;;
  *) die "usage: $0 start|stop|status|check [STATE_FOLDER]" ;;
esac
