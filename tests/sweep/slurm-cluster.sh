#!/usr/bin/env bash
# A private, single-node Slurm (Debian's slurm-wlm + munge) that a test starts in a temporary folder and
# stops afterwards. Nothing outside DIR is written, DIR gets its own munge key (not /etc/munge/munge.key),
# and no system munged, slurmctld or slurmd (nor /run/munge) is used or touched.
#
#   slurm-cluster.sh available              exit 0 if we can run a cluster here, else say why and exit 77
#   slurm-cluster.sh start DIR              start munged, slurmctld and slurmd under DIR (absent or empty);
#                                           on success print `export SLURM_CONF=DIR/slurm.conf` on stdout
#   slurm-cluster.sh wait DIR JOBID [TIMEOUT_S]
#                                           wait (default 120 s) until JOBID, all array tasks included, has
#                                           left the queue; print "JOBID STATE EXITCODE" per task.
#                                           exit 0: all tasks COMPLETED (or their states are unknown),
#                                           1: timeout or error, 2: some task ended in another state
#   slurm-cluster.sh stop DIR               cancel the cluster's jobs, stop slurmd, slurmctld and munged by
#                                           their pid files, wait for them to exit; idempotent
#
# Typical use in a test:
#   dir=$(mktemp -d); trap 'tests/sweep/slurm-cluster.sh stop "$dir"' EXIT
#   eval "$(tests/sweep/slurm-cluster.sh start "$dir")"
#   jobid=$(sbatch --parsable job.sh); tests/sweep/slurm-cluster.sh wait "$dir" "$jobid" 60
#
# Layout of DIR: slurm.conf, munge/ (key, socket, pid, seed), log/ (every daemon's log), ctld-state/,
# slurmd-spool/, jobcomp.txt (one line per finished job or array task), *.pid.
#
# Ports: SlurmctldPort and SlurmdPort are drawn at random in 20000-32767 (below Linux's default
# ephemeral range 32768-60999, so no outgoing connection holds them), skipping any port that appears in
# /proc/net/tcp{,6} in any state (TIME_WAIT included); a daemon that still fails to bind is retried with
# new ports. Every address used is 127.0.0.1 (NodeAddr, SlurmctldHost's address).
#
# Each daemon is started with UAVCOSIM_SLURM_CLUSTER=DIR in its environment. `stop` signals a pid from a
# pid file only if that process carries this marker, so a recycled pid is never killed; it also uses the
# marker to find slurmstepd processes the cluster left behind (slurmd does not stop its steps on exit).
#
# Environment: SLURM_CLUSTER_START_TIMEOUT (s, default 30) bounds how long `start` waits for an idle node.
set -euo pipefail

prog=$(basename "$0")
PATH=$PATH:/usr/sbin:/sbin # munged, slurmctld and slurmd live there
marker_var=UAVCOSIM_SLURM_CLUSTER

die() { echo "$prog: $*" >&2; exit 1; }

usage() {
  sed -n '6,16p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

# --- process helpers -------------------------------------------------------------------------------

# True if PID is a live (non-zombie) process that carries the marker of cluster DIR.
is_ours() {
  local pid=$1 dir=$2 state
  [[ $pid =~ ^[0-9]+$ ]] || return 1
  [ -r "/proc/$pid/stat" ] || return 1
  state=$(sed 's/^.*) //' "/proc/$pid/stat" 2>/dev/null | cut -d' ' -f1) || return 1
  [ "$state" != Z ] && [ "$state" != X ] || return 1
  grep -zqxF "$marker_var=$dir" "/proc/$pid/environ" 2>/dev/null
}

# True if PID exists and is not a zombie (regardless of marker).
is_alive() {
  local pid=$1 state
  [ -r "/proc/$pid/stat" ] || return 1
  state=$(sed 's/^.*) //' "/proc/$pid/stat" 2>/dev/null | cut -d' ' -f1) || return 1
  [ "$state" != Z ] && [ "$state" != X ]
}

# Signal PID with TERM if it is ours, wait up to SECS for it to exit, then KILL it.
stop_pid() {
  local pid=$1 dir=$2 what=$3 secs=${4:-15} i
  is_ours "$pid" "$dir" || return 0
  kill -TERM "$pid" 2>/dev/null || return 0
  for ((i = 0; i < secs * 10; i++)); do
    is_alive "$pid" || return 0
    sleep 0.1
  done
  echo "$prog: $what (pid $pid) still running after ${secs}s of SIGTERM: sending SIGKILL" >&2
  kill -KILL "$pid" 2>/dev/null || true
  for ((i = 0; i < 50; i++)); do
    is_alive "$pid" || return 0
    sleep 0.1
  done
  echo "$prog: $what (pid $pid) did not exit even after SIGKILL" >&2
  return 1
}

# Stop the daemon whose pid file is FILE (and the pid we launched, in case it died before writing one).
stop_daemon() {
  local dir=$1 name=$2 secs=${3:-15} pid rc=0
  for f in "$dir/$name.pid" "$dir/$name.launch.pid"; do
    [ -f "$f" ] || continue
    pid=$(tr -dc '0-9' <"$f" 2>/dev/null || true)
    [ -n "$pid" ] || continue
    stop_pid "$pid" "$dir" "$name" "$secs" || rc=1
  done
  return $rc
}

# Every live process carrying DIR's marker, except this script and its ancestors.
marked_pids() {
  local dir=$1 f p self_chain=" " q
  q=$$
  while [ -n "$q" ] && [ "$q" -gt 1 ]; do
    self_chain+="$q "
    q=$(sed 's/^.*) //' "/proc/$q/stat" 2>/dev/null | cut -d' ' -f2) || break
  done
  for f in $(grep -lzxF "$marker_var=$dir" /proc/[0-9]*/environ 2>/dev/null || true); do
    p=${f#/proc/}
    p=${p%/environ}
    [[ $self_chain == *" $p "* ]] && continue
    is_ours "$p" "$dir" && echo "$p"
  done
  return 0
}

# Every live descendant of the pids given (not the pids themselves), deepest last.
descendants() {
  ps -e -o pid= -o ppid= -o stat= | awk -v roots="$*" '
    BEGIN { n = split(roots, r, " "); for (i = 1; i <= n; i++) want[r[i]] = 1 }
    $3 !~ /^Z/ { parent[$1] = $2 }
    END {
      do {
        grew = 0
        for (p in parent) if (!(p in want) && (parent[p] in want)) { want[p] = 1; grew = 1; out[++m] = p }
      } while (grew)
      for (i = 1; i <= m; i++) print out[i]
    }'
}

# --- commands ----------------------------------------------------------------------------------------

cmd_available() {
  local missing=() c
  for c in munged munge unmunge slurmctld slurmd sbatch squeue sinfo scontrol scancel ps; do
    command -v "$c" >/dev/null 2>&1 || missing+=("$c")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "$prog: Slurm/munge not available: missing ${missing[*]} (install slurm-wlm munge: scripts/setup.sh)" >&2
    exit 77
  fi
  if [ "$(id -u)" -ne 0 ]; then
    echo "$prog: Slurm/munge available but not runnable: the private cluster runs its daemons as root, and we are $(id -un)" >&2
    exit 77
  fi
  local plugindir=/usr/lib/x86_64-linux-gnu/slurm-wlm
  if [ -d "$plugindir" ]; then
    for c in auth_munge cred_munge proctrack_linuxproc task_none select_cons_tres jobcomp_filetxt; do
      [ -e "$plugindir/$c.so" ] || { echo "$prog: Slurm plugin $c.so missing from $plugindir" >&2; exit 77; }
    done
  fi
  exit 0
}

# A TCP port in 20000-32767 that no socket on this machine uses in any state, and not in "$@".
free_port() {
  local used p i
  local hex
  used=" "
  for hex in $(awk 'NR > 1 { split($2, a, ":"); print a[2] }' /proc/net/tcp /proc/net/tcp6 2>/dev/null | sort -u); do
    used+="$((16#$hex)) "
  done
  for ((i = 0; i < 200; i++)); do
    p=$((20000 + (RANDOM * 32768 + RANDOM) % 12768))
    [[ $used == *" $p "* ]] && continue
    [[ " $* " == *" $p "* ]] && continue
    echo "$p"
    return 0
  done
  return 1
}

# Last lines of a log (to stderr), with a header.
show_log() {
  local f=$1 n=${2:-25}
  if [ -s "$f" ]; then
    echo "---- last $n lines of $f ----" >&2
    tail -n "$n" "$f" >&2
    echo "----" >&2
  elif [ -e "$f" ]; then
    echo "---- $f is empty ----" >&2
  else
    echo "---- $f does not exist ----" >&2
  fi
}

start_fail() {
  local dir=$1 what=$2
  shift 2
  echo "$prog: start failed: $what" >&2
  for f in "$@"; do show_log "$f"; done
  echo "$prog: stopping what was started under $dir" >&2
  do_stop "$dir" >&2 || true
  exit 1
}

write_conf() {
  local dir=$1 ctld_port=$2 slurmd_port=$3 host cpus mem_mib
  host=$(hostname -s)
  cpus=$(nproc)
  mem_mib=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.8 }' /proc/meminfo)
  [ "$mem_mib" -ge 1 ] || mem_mib=1
  cat >"$dir/slurm.conf" <<EOF
# Written by tests/sweep/slurm-cluster.sh: a private single-node cluster, everything under $dir.
ClusterName=uavcosim-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/jobcomp.txt
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
MailProg=/bin/true
KillWait=5
InactiveLimit=0
SchedulerParameters=batch_sched_delay=0
StateSaveLocation=$dir/ctld-state
SlurmdSpoolDir=$dir/slurmd-spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mib State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munged() {
  local dir=$1 m=$1/munge
  mkdir -p "$m"
  chmod 700 "$m"
  local sock=$m/munge.socket
  # sun_path holds 108 bytes; munged also makes "$sock.lock".
  [ ${#sock} -le 100 ] || start_fail "$dir" "munge socket path too long for a unix socket (${#sock} > 100 chars): $sock; use a shorter DIR"
  if ! mungekey --create --keyfile="$m/munge.key" >"$dir/log/mungekey.out" 2>&1; then
    dd if=/dev/urandom of="$m/munge.key" bs=1024 count=1 status=none ||
      start_fail "$dir" "could not create a munge key in $m" "$dir/log/mungekey.out"
  fi
  chown root:root "$m/munge.key"
  chmod 400 "$m/munge.key"
  # munged forks; its parent returns once the daemon is ready (or has failed).
  if ! env "$marker_var=$dir" munged --force \
      --socket="$sock" --key-file="$m/munge.key" --pid-file="$m/munged.pid" \
      --log-file="$dir/log/munged.log" --seed-file="$m/munged.seed" \
      </dev/null >"$dir/log/munged.out" 2>&1; then
    start_fail "$dir" "munged did not start" "$dir/log/munged.out" "$dir/log/munged.log"
  fi
  ln -sf munge/munged.pid "$dir/munged.pid"
  local i
  for ((i = 0; i < 50; i++)); do
    if munge -n -S "$sock" 2>/dev/null | unmunge -S "$sock" >/dev/null 2>&1; then
      return 0
    fi
    sleep 0.1
  done
  munge -n -S "$sock" 2>&1 | unmunge -S "$sock" >"$dir/log/munge-check.out" 2>&1 || true
  start_fail "$dir" "munged runs but 'munge -n | unmunge' on $sock fails" "$dir/log/munge-check.out" "$dir/log/munged.log"
}

# Start slurmctld and slurmd; return 0 when the node is idle, 3 if a daemon could not bind its port
# (caller retries with new ports); any other failure ends the script.
start_slurm() {
  local dir=$1 timeout=$2 host i state pid_ctld pid_d
  host=$(hostname -s)
  export SLURM_CONF=$dir/slurm.conf
  env "$marker_var=$dir" slurmctld -D -f "$dir/slurm.conf" </dev/null >>"$dir/log/slurmctld.out" 2>&1 &
  pid_ctld=$!
  echo "$pid_ctld" >"$dir/slurmctld.launch.pid"
  env "$marker_var=$dir" slurmd -D -f "$dir/slurm.conf" </dev/null >>"$dir/log/slurmd.out" 2>&1 &
  pid_d=$!
  echo "$pid_d" >"$dir/slurmd.launch.pid"
  for ((i = 0; i < timeout * 5; i++)); do
    for d in slurmctld slurmd; do
      local p=$pid_ctld
      [ $d = slurmd ] && p=$pid_d
      if ! is_alive "$p"; then
        wait "$p" 2>/dev/null || true
        if grep -qiE 'address already in use|unable to bind|error binding' "$dir/log/$d.log" "$dir/log/$d.out" 2>/dev/null; then
          echo "$prog: $d could not bind its port; retrying with other ports" >&2
          return 3
        fi
        start_fail "$dir" "$d exited during start-up" "$dir/log/$d.out" "$dir/log/$d.log"
      fi
    done
    state=$(timeout 5 sinfo -h -N -n "$host" -o '%t' 2>/dev/null | head -n1 || true)
    case $state in
      idle) return 0 ;;
      drain* | drng | down* | fail*)
        # A node that came up DOWN/DRAINED will not heal by itself here: say why.
        scontrol show node "$host" >"$dir/log/node-state.out" 2>&1 || true
        start_fail "$dir" "node $host is '$state' instead of idle" "$dir/log/node-state.out" "$dir/log/slurmd.log" "$dir/log/slurmctld.log" ;;
    esac
    sleep 0.2
  done
  sinfo -N >"$dir/log/sinfo.out" 2>&1 || true
  start_fail "$dir" "node $host not idle after ${timeout}s (last state: '${state:-none}')" \
    "$dir/log/sinfo.out" "$dir/log/slurmctld.log" "$dir/log/slurmd.log"
}

cmd_start() {
  [ $# -eq 1 ] || usage
  local dir timeout=${SLURM_CLUSTER_START_TIMEOUT:-30} attempt rc ctld_port slurmd_port
  [ "$(id -u)" -eq 0 ] || die "start: must run as root (see '$prog available')"
  dir=$(realpath -m -- "$1")
  if [ -e "$dir" ]; then
    [ -d "$dir" ] || die "start: $dir exists and is not a directory"
    [ -z "$(ls -A "$dir")" ] || die "start: $dir is not empty; give a fresh temporary folder (e.g. from mktemp -d)"
  fi
  mkdir -p "$dir/log" "$dir/ctld-state" "$dir/slurmd-spool"
  chmod 700 "$dir"
  start_munged "$dir"
  for attempt in 1 2 3; do
    ctld_port=$(free_port) || start_fail "$dir" "no free TCP port found in 20000-32767"
    slurmd_port=$(free_port "$ctld_port") || start_fail "$dir" "no free TCP port found in 20000-32767"
    write_conf "$dir" "$ctld_port" "$slurmd_port"
    rc=0
    start_slurm "$dir" "$timeout" || rc=$?
    [ $rc -eq 0 ] && break
    stop_daemon "$dir" slurmd 10 || true
    stop_daemon "$dir" slurmctld 10 || true
    rm -f "$dir"/slurmd.pid "$dir"/slurmctld.pid "$dir"/*.launch.pid
    [ $attempt -lt 3 ] || start_fail "$dir" "slurmctld/slurmd could not bind their ports in 3 attempts" \
      "$dir/log/slurmctld.log" "$dir/log/slurmd.log"
  done
  echo "export SLURM_CONF=$dir/slurm.conf"
}

do_stop() {
  local dir=$1 rc=0 ids i
  dir=$(realpath -m -- "$dir")
  [ -d "$dir" ] || return 0
  # 1. Cancel the cluster's jobs while slurmctld still runs, so that slurmstepd ends them cleanly.
  if [ -f "$dir/slurm.conf" ] && [ -f "$dir/slurmctld.pid" ] && is_ours "$(tr -dc '0-9' <"$dir/slurmctld.pid")" "$dir"; then
    export SLURM_CONF=$dir/slurm.conf
    ids=$(timeout 10 squeue -h -o '%A' 2>/dev/null || true)
    if [ -n "$ids" ]; then
      # shellcheck disable=SC2086
      timeout 10 scancel $ids 2>/dev/null || true
      for ((i = 0; i < 100; i++)); do
        [ -z "$(timeout 5 squeue -h -o '%A' 2>/dev/null || true)" ] && break
        sleep 0.1
      done
    fi
  fi
  # 2. The daemons, compute side first.
  stop_daemon "$dir" slurmd 15 || rc=1
  # 3. Steps slurmd left behind (slurmctld was not there to cancel their jobs): slurmstepd carries
  #    slurmd's environment, hence the marker; it ignores SIGTERM, so its job's processes (its
  #    descendants, found by parentage) are stopped first, then slurmstepd itself.
  local p keep=" " steps=()
  for f in "$dir/slurmctld.pid" "$dir/slurmctld.launch.pid" "$dir/munged.pid" "$dir/munged.launch.pid"; do
    [ -f "$f" ] && keep+="$(tr -dc '0-9' <"$f" 2>/dev/null || true) "
  done
  for p in $(marked_pids "$dir"); do
    # Not slurmctld or munged, nor a child of theirs (slurmctld's slurmscriptd).
    [[ $keep == *" $p "* ]] && continue
    [[ $keep == *" $(sed 's/^.*) //' "/proc/$p/stat" 2>/dev/null | cut -d' ' -f2) "* ]] && continue
    steps+=("$p")
  done
  if [ ${#steps[@]} -gt 0 ]; then
    for p in $(descendants "${steps[@]}"); do
      echo "$prog: stopping leftover job process $p ($(tr '\0' ' ' <"/proc/$p/cmdline" 2>/dev/null || true))" >&2
      kill -TERM "$p" 2>/dev/null || true
    done
    sleep 0.5
    for p in $(descendants "${steps[@]}"); do kill -KILL "$p" 2>/dev/null || true; done
    for p in "${steps[@]}"; do
      echo "$prog: stopping leftover process $p ($(tr '\0' ' ' <"/proc/$p/cmdline" 2>/dev/null || true))" >&2
      stop_pid "$p" "$dir" "leftover process" 2 || rc=1
    done
  fi
  stop_daemon "$dir" slurmctld 15 || rc=1
  stop_daemon "$dir" munged 10 || rc=1
  # 4. Anything else still carrying the marker is ours and must not outlive the cluster.
  for p in $(marked_pids "$dir"); do
    echo "$prog: stopping leftover process $p ($(tr '\0' ' ' <"/proc/$p/cmdline" 2>/dev/null || true))" >&2
    stop_pid "$p" "$dir" "leftover process" 2 || rc=1
  done
  return $rc
}

cmd_stop() {
  [ $# -eq 1 ] || usage
  do_stop "$1" || die "stop: some process of the cluster in $1 did not exit"
}

# "JOBID[_TASK] STATE EXITCODE" for each line of `scontrol show job -o` or jobcomp.txt on stdin that
# belongs to job $1 (array tasks included), sorted by task.
task_states() {
  awk -v j="$1" '{
    id = ""; aj = ""; at = ""; st = ""; ec = ""
    for (i = 1; i <= NF; i++) {
      n = index($i, "="); k = substr($i, 1, n - 1); v = substr($i, n + 1)
      if (k == "JobId") id = v
      else if (k == "ArrayJobId") aj = v
      else if (k == "ArrayTaskId") at = v
      else if (k == "JobState") st = v
      else if (k == "ExitCode") ec = v
    }
    if (id == j || aj == j) print ((aj != "" && at != "") ? aj "_" at : id), st, ec
  }' | sort -t_ -k2,2n
}

cmd_wait() {
  if [ $# -lt 2 ] || [ $# -gt 3 ]; then usage; fi
  local dir jobid=$2 timeout=${3:-120} start out rc states
  dir=$(realpath -m -- "$1")
  [[ $jobid =~ ^[0-9]+$ ]] || die "wait: JOBID must be a number (sbatch --parsable prints it), got '$jobid'"
  [[ $timeout =~ ^[0-9]+$ ]] || die "wait: TIMEOUT_S must be a whole number of seconds, got '$timeout'"
  [ -f "$dir/slurm.conf" ] || die "wait: no cluster in $dir (no slurm.conf)"
  export SLURM_CONF=$dir/slurm.conf
  start=$SECONDS
  while :; do
    rc=0
    out=$(timeout 10 squeue -h -j "$jobid" -o '%i %T %r' 2>&1) || rc=$?
    if [ $rc -ne 0 ]; then
      # A job purged from slurmctld's memory is reported as invalid: it has left the queue.
      grep -qi 'invalid job id' <<<"$out" && { out=; rc=0; }
    fi
    [ $rc -eq 0 ] && [ -z "$out" ] && break
    if ((SECONDS - start >= timeout)); then
      echo "$prog: wait: job $jobid still in the queue after ${timeout}s:" >&2
      if [ $rc -ne 0 ]; then
        echo "$out" >&2
        show_log "$dir/log/slurmctld.log" 15
      else
        sed 's/^/  /' <<<"$out" >&2
      fi
      exit 1
    fi
    sleep 0.5
  done
  # Final states: from slurmctld while it remembers the job (MinJobAge, 300 s), else from jobcomp.txt.
  states=$( (timeout 10 scontrol show job -o "$jobid" 2>/dev/null || true) | task_states "$jobid")
  if [ -z "$states" ] && [ -f "$dir/jobcomp.txt" ]; then
    states=$(task_states "$jobid" <"$dir/jobcomp.txt")
  fi
  if [ -z "$states" ]; then
    echo "$prog: wait: job $jobid has left the queue; its final state is not known (check its output files)" >&2
    exit 0
  fi
  echo "$states"
  if awk '$2 != "COMPLETED" { bad = 1 } END { exit !bad }' <<<"$states"; then
    echo "$prog: wait: some task of job $jobid did not complete" >&2
    exit 2
  fi
}

[ $# -ge 1 ] || usage
cmd=$1
shift
case $cmd in
  available) cmd_available "$@" ;;
  start) cmd_start "$@" ;;
  stop) cmd_stop "$@" ;;
  wait) cmd_wait "$@" ;;
  -h | --help | help) usage ;;
  *) echo "$prog: unknown command '$cmd'" >&2; usage ;;
esac
