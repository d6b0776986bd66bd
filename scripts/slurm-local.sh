#!/usr/bin/env bash
# A one-node SLURM cluster on this machine, for tests and CI (Debian's slurmctld, slurmd and munge).
#
#   scripts/slurm-local.sh install       # apt-get install the daemons (root), when missing
#   scripts/slurm-local.sh start DIR     # key, config, state and logs under DIR; prints SLURM_CONF=...
#   scripts/slurm-local.sh stop DIR      # stops the daemons it started there
#
# One node, localnode at 127.0.0.1, with this machine's CPUs and memory; SlurmUser root; no cgroups
# (proctrack/linuxproc, task/none); munged (unless one answers already) runs as the munge user with a
# key generated for it.  Ports:
# SLURM_LOCAL_PORT (default 16817) for slurmctld, +1 slurmd, +2 MariaDB, +3 slurmdbd.  Accounting goes
# to a slurmdbd over a MariaDB of its own in DIR when both are installed (so sacct answers, as
# submitit expects); else it is off and submitit warns that sacct fails, then reads its job files.
set -euo pipefail

cmd="${1:-}"
dir="${2:-}"
PACKAGES="slurmctld slurmd slurm-client munge slurmdbd mariadb-server"

need_root() {
    if [ "$(id -u)" != 0 ]; then
        echo "error: $0 $cmd: needs root (the daemons run as root / munge)" >&2
        exit 2
    fi
}

install() {
    need_root
    if command -v slurmctld >/dev/null && command -v slurmd >/dev/null && command -v munged >/dev/null &&
        command -v slurmdbd >/dev/null && command -v mariadbd >/dev/null; then
        return 0
    fi
    export DEBIAN_FRONTEND=noninteractive
    # shellcheck disable=SC2086
    apt-get install -y -q --no-install-recommends $PACKAGES >/dev/null ||
        { apt-get update -q >/dev/null && apt-get install -y -q --no-install-recommends $PACKAGES >/dev/null; }
}

wait_for() { # seconds, command...
    local n="$1"
    shift
    for _ in $(seq "$n"); do
        if "$@" >/dev/null 2>&1; then return 0; fi
        sleep 1
    done
    return 1
}

start_munge() { # on its default socket (sacctmgr's connections to slurmdbd look for it there); one already
    # answering there is used as it is
    if munge -n >/dev/null 2>&1; then
        return 0
    fi
    mkdir -p /run/munge
    local m # munged's own files, in a folder the munge user can reach (DIR may sit under a private one)
    m="$(mktemp -d /tmp/slurm-local-munge.XXXXXX)"
    echo "$m" >"$dir/munge_dir"
    chown munge: /run/munge "$m"
    chmod 0755 /run/munge
    chmod 0700 "$m"
    dd if=/dev/urandom of="$m/munge.key" bs=1024 count=1 status=none
    chown munge: "$m/munge.key"
    chmod 0400 "$m/munge.key"
    runuser -u munge -- munged --key-file="$m/munge.key" --pid-file="$m/munged.pid" --log-file="$m/munged.log" \
        --seed-file="$m/munge.seed"
    wait_for 10 munge -n
}

start_accounting() { # port: a MariaDB of its own in DIR (127.0.0.1:port+2) under slurmdbd (port+3)
    local port="$1"
    mkdir -p "$dir/db"
    mariadb-install-db --no-defaults --datadir="$dir/db" --user=root --auth-root-authentication-method=normal \
        >"$dir/log/mariadb-install.log" 2>&1
    mariadbd --no-defaults --datadir="$dir/db" --user=root --bind-address=127.0.0.1 --port=$((port + 2)) \
        --socket="$dir/db/mariadb.sock" --pid-file="$dir/mariadb.pid" --log-error="$dir/log/mariadb.log" \
        --innodb-buffer-pool-size=64M </dev/null >/dev/null 2>&1 &
    wait_for 60 mariadb-admin --socket="$dir/db/mariadb.sock" -u root ping
    mariadb --socket="$dir/db/mariadb.sock" -u root -e "CREATE DATABASE IF NOT EXISTS slurm_acct_db;
        CREATE USER IF NOT EXISTS 'slurm'@'127.0.0.1' IDENTIFIED BY 'slurm-local';
        GRANT ALL ON slurm_acct_db.* TO 'slurm'@'127.0.0.1';"
    cat >"$dir/slurmdbd.conf" <<END
AuthType=auth/munge
DbdHost=localhost
DbdAddr=127.0.0.1
DbdPort=$((port + 3))
SlurmUser=root
PidFile=$dir/slurmdbd.pid
LogFile=$dir/log/slurmdbd.log
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=$((port + 2))
StorageUser=slurm
StoragePass=slurm-local
StorageLoc=slurm_acct_db
END
    chmod 0600 "$dir/slurmdbd.conf"
}

start() {
    need_root
    [ -n "$dir" ] || { echo "error: $0 start DIR: DIR missing" >&2; exit 2; }
    mkdir -p "$dir"/{state,spool,log}
    dir="$(cd "$dir" && pwd)"
    local port="${SLURM_LOCAL_PORT:-16817}"
    local cpus mem accounting="AccountingStorageType=accounting_storage/none"
    cpus="$(nproc)"
    mem="$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)"
    start_munge
    if command -v slurmdbd >/dev/null && command -v mariadbd >/dev/null; then
        start_accounting "$port"
        accounting="AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
AccountingStoragePort=$((port + 3))"
    fi
    cat >"$dir/slurm.conf" <<END
ClusterName=local
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
$accounting
NodeName=localnode NodeAddr=127.0.0.1 NodeHostname=$(hostname) CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=localnode Default=YES MaxTime=INFINITE State=UP
END
    export SLURM_CONF="$dir/slurm.conf"
    if [ -s "$dir/slurmdbd.conf" ]; then
        slurmdbd
        if ! wait_for 30 sacctmgr -n list cluster; then
            echo "error: slurmdbd did not come up; logs in $dir/log" >&2
            stop
            exit 1
        fi
        sacctmgr -i -Q add cluster local >/dev/null 2>&1 || true
    fi
    slurmctld -f "$SLURM_CONF"
    slurmd -f "$SLURM_CONF" -N localnode
    if ! wait_for 30 bash -c "sinfo -h -N -o '%t' | grep -Eq '^(idle|mix|alloc)'"; then
        echo "error: the local SLURM node did not come up; logs in $dir/log" >&2
        stop
        exit 1
    fi
    echo "SLURM_CONF=$SLURM_CONF"
}

stop() {
    [ -n "$dir" ] || { echo "error: $0 stop DIR: DIR missing" >&2; exit 2; }
    local m=""
    [ -s "$dir/munge_dir" ] && m="$(cat "$dir/munge_dir")"
    local pids="$dir/slurmd.pid $dir/slurmctld.pid $dir/slurmdbd.pid $dir/mariadb.pid ${m:+$m/munged.pid}"
    for pidfile in $pids; do
        if [ -s "$pidfile" ]; then
            kill "$(cat "$pidfile")" 2>/dev/null || true
        fi
    done
    for pidfile in $pids; do
        if [ -s "$pidfile" ]; then
            local pid
            pid="$(cat "$pidfile")"
            wait_for 15 bash -c "! kill -0 $pid" || kill -9 "$pid" 2>/dev/null || true
        fi
    done
    if [ -n "$m" ]; then
        rm -rf "$m" "$dir/munge_dir"
    fi
}

case "$cmd" in
install) install ;;
start) start ;;
stop) stop ;;
*)
    echo "usage: $0 install | start DIR | stop DIR" >&2
    exit 2
    ;;
esac
