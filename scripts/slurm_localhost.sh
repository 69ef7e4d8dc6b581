#!/usr/bin/env bash
# A single-node SLURM cluster on localhost, for testing the workflow's SLURM
# profile (profiles/slurm) for real: sbatch, srun, sacct and a slurmdbd with
# accounting in MariaDB, all on this machine.
#
#   scripts/slurm_localhost.sh start    install what is missing (apt), start, wait until ready
#   scripts/slurm_localhost.sh status   which of its daemons run (exit 0 only if all do)
#   scripts/slurm_localhost.sh env      the line to paste for using it from a shell
#   scripts/slurm_localhost.sh stop     cancel its jobs, stop exactly the daemons it started
#
# Everything lives in one directory of its own, $TRIAX_SLURM_DIR (default
# /tmp/triax-slurm): configuration (etc/slurm.conf, etc/slurmdbd.conf), munge
# key and socket, a private MariaDB data directory on 127.0.0.1:$TRIAX_SLURM_DB_PORT
# (default 3307), spool, state, logs and pid files. No system service is
# touched: the daemons are started by hand (no systemd needed, and none used
# where it runs), the packages' own services are kept from starting during the
# install, and MariaDB, munge and SLURM use their own sockets and files. SLURM
# commands find the cluster through SLURM_CONF=$TRIAX_SLURM_DIR/etc/slurm.conf;
# if /etc/slurm/slurm.conf does not exist, a symlink to it is made there too
# (and removed by `stop`) so plain `sinfo` works.
#
# Cluster `triax`, partition `triax` (default) with node $(hostname -s):
# CPUs = nproc, RealMemory = MemTotal less 1 GiB; account `triax` with user
# root (and $SUDO_USER, and the users in $TRIAX_SLURM_USERS). Needs root.
# `start` is idempotent: what already runs is left running.
set -euo pipefail

ME=slurm_localhost
D=${TRIAX_SLURM_DIR:-/tmp/triax-slurm}
DB_PORT=${TRIAX_SLURM_DB_PORT:-3307}
CLUSTER=triax
PARTITION=triax
ACCOUNT=triax
CTLD_PORT=6817
SLURMD_PORT=6818
DBD_PORT=6819
CONF=$D/etc/slurm.conf
DBD_CONF=$D/etc/slurmdbd.conf
MUNGE_SOCKET=$D/munge/munge.socket
DB_SOCKET=$D/mysql.sock
ETC_LINK=/etc/slurm/slurm.conf
PACKAGES=(munge slurm-wlm slurmdbd mariadb-server)
WAIT_S=${TRIAX_SLURM_WAIT_S:-90}
export SLURM_CONF=$CONF

die() { echo "$ME: error: $*" >&2; exit 1; }
say() { echo "$ME: $*"; }

# --- pid files: a daemon counts as ours only if its pid file names a live
# process with the expected command name.
pid_of() {  # name pidfile -> prints the pid if that process runs
    local comm=$1 pidfile=$2 pid
    [[ -s $pidfile ]] || return 1
    pid=$(tr -dc 0-9 < "$pidfile")
    [[ -n $pid && -d /proc/$pid ]] || return 1
    [[ $(cat "/proc/$pid/comm" 2>/dev/null) == "$comm" ]] || return 1
    echo "$pid"
}
running() { pid_of "$1" "$2" > /dev/null; }

wait_for() {  # description command... : retry for WAIT_S seconds
    local what=$1; shift
    local t0=$SECONDS
    until "$@" > /dev/null 2>&1; do
        (( SECONDS - t0 < WAIT_S )) || return 1
        sleep 1
    done
}

port_free_or_ours() {  # port what pidfile comm
    local port=$1 what=$2
    if running "$4" "$3"; then return 0; fi
    if ss -Hltn "sport = :$port" 2>/dev/null | grep -q .; then
        die "port $port ($what) is in use by a process this script did not start"
    fi
}

# --- installation -----------------------------------------------------------
missing_packages() {
    local p out=()
    for p in "${PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || out+=("$p")
    done
    echo "${out[@]:-}"
}

install_packages() {
    local missing
    missing=$(missing_packages)
    [[ -z $missing ]] && return 0
    command -v apt-get > /dev/null || die "packages missing ($missing) and no apt-get to install them"
    say "installing $missing (apt-get)"
    # Keep the packages' init scripts from starting system services
    # (a system MariaDB, munge, slurmd...): this script starts its own.
    local policy=/usr/sbin/policy-rc.d made_policy=0
    if [[ ! -e $policy ]]; then
        printf '#!/bin/sh\n# temporary, by triax scripts/slurm_localhost.sh\nexit 101\n' > "$policy"
        chmod 755 "$policy"
        made_policy=1
    fi
    local log=$D/log/apt.log rc=0
    {
        DEBIAN_FRONTEND=noninteractive apt-get update -q &&
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing
    } > "$log" 2>&1 || rc=$?
    (( made_policy )) && rm -f "$policy"
    (( rc == 0 )) || die "apt-get could not install $missing (exit $rc): $(tail -n 1 "$log") (log: $log)"
}

need_commands() {
    local c
    for c in munged munge unmunge mariadbd mariadb mariadb-admin mariadb-install-db \
             slurmdbd slurmctld slurmd sacctmgr sinfo sacct sbatch srun scontrol ss; do
        command -v "$c" > /dev/null || die "command $c not found after the install (package missing?)"
    done
}

# --- configuration ----------------------------------------------------------
write_if_changed() {  # path mode: content on stdin
    local path=$1 mode=$2 tmp
    tmp=$(mktemp "$path.XXXXXX")
    cat > "$tmp"
    chmod "$mode" "$tmp"
    if [[ -f $path ]] && cmp -s "$tmp" "$path"; then rm -f "$tmp"; else mv -f "$tmp" "$path"; fi
}

write_config() {
    local node cpus mem_kb mem_mb
    node=$(hostname -s)
    cpus=$(nproc)
    mem_kb=$(awk '/^MemTotal:/ {print $2}' /proc/meminfo)
    mem_mb=$(( mem_kb / 1024 - 1024 ))
    (( mem_mb > 512 )) || die "too little memory for a node (MemTotal ${mem_kb} kB)"
    [[ -s $D/db.pass ]] || { (umask 077; head -c 18 /dev/urandom | base64 | tr -dc A-Za-z0-9 > "$D/db.pass"); }

    write_if_changed "$CONF" 644 <<EOF
# Single-node SLURM on localhost for the triax workflow's tests.
# Written by scripts/slurm_localhost.sh: edits are overwritten.
ClusterName=$CLUSTER
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$MUNGE_SOCKET
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
SlurmdParameters=config_overrides
ReturnToService=2
StateSaveLocation=$D/spool/ctld
SlurmdSpoolDir=$D/spool/d
SlurmctldPidFile=$D/run/slurmctld.pid
SlurmdPidFile=$D/run/slurmd.pid
SlurmctldLogFile=$D/log/slurmctld.log
SlurmdLogFile=$D/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=127.0.0.1
AccountingStoragePort=$DBD_PORT
# The munge socket of slurmdbd connections (Slurm's name for it)
AccountingStoragePass=$MUNGE_SOCKET
AccountingStorageEnforce=associations
JobAcctGatherType=jobacct_gather/linux
JobAcctGatherFrequency=30
JobCompType=jobcomp/none
MinJobAge=300
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=$PARTITION Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

    write_if_changed "$DBD_CONF" 600 <<EOF
# slurmdbd of the single-node SLURM on localhost (scripts/slurm_localhost.sh).
AuthType=auth/munge
AuthInfo=socket=$MUNGE_SOCKET
DbdHost=localhost
DbdAddr=127.0.0.1
DbdPort=$DBD_PORT
SlurmUser=root
PidFile=$D/run/slurmdbd.pid
LogFile=$D/log/slurmdbd.log
DebugLevel=info
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=$DB_PORT
StorageUser=slurm
StoragePass=$(cat "$D/db.pass")
StorageLoc=slurm_acct_db
EOF
}

# --- daemons ----------------------------------------------------------------
start_munge() {
    if running munged "$D/munge/munged.pid"; then return 0; fi
    id munge > /dev/null 2>&1 || die "user munge does not exist (package munge broken?)"
    install -d -o munge -g munge -m 0755 "$D/munge"
    chown -R munge:munge "$D/munge"  # munge's uid may differ after a reinstall
    if [[ ! -s $D/munge/munge.key ]]; then
        dd if=/dev/urandom of="$D/munge/munge.key" bs=1024 count=1 status=none
    fi
    chown munge:munge "$D/munge/munge.key"
    chmod 0400 "$D/munge/munge.key"
    rm -f "$MUNGE_SOCKET" "$MUNGE_SOCKET.lock"
    runuser -u munge -- munged --socket="$MUNGE_SOCKET" --key-file="$D/munge/munge.key" \
        --pid-file="$D/munge/munged.pid" --log-file="$D/munge/munged.log" \
        --seed-file="$D/munge/munged.seed" \
        || die "munged did not start: $(tail -n 1 "$D/munge/munged.log" 2>/dev/null)"
    wait_for munge bash -c "munge -n -S '$MUNGE_SOCKET' | unmunge -S '$MUNGE_SOCKET'" \
        || die "munge does not answer on $MUNGE_SOCKET (log: $D/munge/munged.log)"
}

db() { mariadb --no-defaults -S "$DB_SOCKET" -u root "$@"; }

start_mariadb() {
    port_free_or_ours "$DB_PORT" MariaDB "$D/run/mariadbd.pid" mariadbd
    if ! running mariadbd "$D/run/mariadbd.pid"; then
        if [[ ! -d $D/mysql/mysql ]]; then
            rm -rf "$D/mysql"
            mariadb-install-db --no-defaults --datadir="$D/mysql" --user=root \
                --auth-root-authentication-method=socket --skip-test-db > "$D/log/mariadb-install.log" 2>&1 \
                || die "mariadb-install-db failed: $(tail -n 1 "$D/log/mariadb-install.log") (log: $D/log/mariadb-install.log)"
        fi
        rm -f "$DB_SOCKET"
        setsid nohup mariadbd --no-defaults --datadir="$D/mysql" --user=root \
            --socket="$DB_SOCKET" --port="$DB_PORT" --bind-address=127.0.0.1 \
            --pid-file="$D/run/mariadbd.pid" --log-error="$D/log/mariadb.log" \
            --innodb-buffer-pool-size=64M --innodb-log-file-size=64M \
            --innodb-lock-wait-timeout=900 --max-connections=50 --skip-name-resolve \
            < /dev/null > /dev/null 2>&1 &
        wait_for MariaDB mariadb-admin --no-defaults -S "$DB_SOCKET" -u root ping \
            || die "MariaDB did not come up (log: $D/log/mariadb.log)"
    fi
    local pass
    pass=$(cat "$D/db.pass")
    db -e "CREATE DATABASE IF NOT EXISTS slurm_acct_db;
           CREATE USER IF NOT EXISTS 'slurm'@'127.0.0.1' IDENTIFIED BY '$pass';
           CREATE USER IF NOT EXISTS 'slurm'@'localhost' IDENTIFIED BY '$pass';
           ALTER USER 'slurm'@'127.0.0.1' IDENTIFIED BY '$pass';
           ALTER USER 'slurm'@'localhost' IDENTIFIED BY '$pass';
           GRANT ALL ON slurm_acct_db.* TO 'slurm'@'127.0.0.1';
           GRANT ALL ON slurm_acct_db.* TO 'slurm'@'localhost';
           FLUSH PRIVILEGES;" \
        || die "could not create the database slurm_acct_db and its user in MariaDB"
}

start_slurm_daemon() {  # name pidfile port log args...
    local name=$1 pidfile=$2 port=$3 log=$4; shift 4
    port_free_or_ours "$port" "$name" "$pidfile" "$name"
    running "$name" "$pidfile" && return 0
    "$name" "$@" || die "$name did not start: $(tail -n 1 "$log" 2>/dev/null) (log: $log)"
    wait_for "$name" running "$name" "$pidfile" \
        || die "$name exited after starting: $(tail -n 1 "$log" 2>/dev/null) (log: $log)"
}

sacctmgr_has() {  # entity name
    sacctmgr -n -P show "$1" "$2" format="$1" 2>/dev/null | grep -qx "$2"
}

register_accounting() {
    sacctmgr_has account "$ACCOUNT" ||
        sacctmgr -i add account "$ACCOUNT" cluster="$CLUSTER" description="triax tests" organization=triax > /dev/null \
        || die "sacctmgr could not add the account $ACCOUNT"
    local u users
    read -ra users <<< "root ${SUDO_USER:-} ${TRIAX_SLURM_USERS:-}"
    for u in "${users[@]}"; do
        [[ -n $u ]] || continue
        id "$u" > /dev/null 2>&1 || die "user $u (TRIAX_SLURM_USERS) does not exist"
        sacctmgr -n -P show assoc cluster="$CLUSTER" account="$ACCOUNT" user="$u" format=user 2>/dev/null | grep -qx "$u" ||
            sacctmgr -i add user "$u" account="$ACCOUNT" defaultaccount="$ACCOUNT" cluster="$CLUSTER" > /dev/null \
            || die "sacctmgr could not add the user $u to the account $ACCOUNT"
    done
}

node_state() { sinfo -h -n "$(hostname -s)" -o %t 2>/dev/null | head -n 1; }

start() {
    [[ $(id -u) -eq 0 ]] || die "must run as root (apt-get and the daemons)"
    [[ $(uname -s) == Linux ]] || die "Linux only"
    install -d -m 0755 "$D" "$D/etc" "$D/log" "$D/run" "$D/spool/ctld" "$D/spool/d"
    install_packages
    need_commands
    # Every port free (or held by this script's own daemon) before starting any.
    port_free_or_ours "$DB_PORT" MariaDB "$D/run/mariadbd.pid" mariadbd
    port_free_or_ours "$DBD_PORT" slurmdbd "$D/run/slurmdbd.pid" slurmdbd
    port_free_or_ours "$CTLD_PORT" slurmctld "$D/run/slurmctld.pid" slurmctld
    port_free_or_ours "$SLURMD_PORT" slurmd "$D/run/slurmd.pid" slurmd
    write_config
    start_munge
    start_mariadb

    start_slurm_daemon slurmdbd "$D/run/slurmdbd.pid" "$DBD_PORT" "$D/log/slurmdbd.log"
    wait_for slurmdbd sacctmgr -n show cluster \
        || die "slurmdbd does not answer sacctmgr (log: $D/log/slurmdbd.log)"
    sacctmgr_has cluster "$CLUSTER" || sacctmgr -i add cluster "$CLUSTER" > /dev/null \
        || die "sacctmgr could not add the cluster $CLUSTER"

    start_slurm_daemon slurmctld "$D/run/slurmctld.pid" "$CTLD_PORT" "$D/log/slurmctld.log"
    start_slurm_daemon slurmd "$D/run/slurmd.pid" "$SLURMD_PORT" "$D/log/slurmd.log" -N "$(hostname -s)"
    register_accounting

    if [[ ! -e $ETC_LINK && ! -L $ETC_LINK ]]; then
        install -d -m 0755 "$(dirname "$ETC_LINK")"
        ln -s "$CONF" "$ETC_LINK"
    fi

    # A node left down or drained by an earlier run comes back.
    case $(node_state) in
        down*|drain*|drng*) scontrol update nodename="$(hostname -s)" state=resume > /dev/null 2>&1 || true ;;
    esac
    wait_for "node idle" bash -c "[[ \$(sinfo -h -n '$(hostname -s)' -o %t | head -n 1) == idle* || \
        \$(sinfo -h -n '$(hostname -s)' -o %t | head -n 1) == mix* || \
        \$(sinfo -h -n '$(hostname -s)' -o %t | head -n 1) == alloc* ]]" \
        || die "node $(hostname -s) is not idle (state: $(node_state); logs: $D/log/slurmctld.log, $D/log/slurmd.log)"
    wait_for sacct sacct -n -X -S now-1hours \
        || die "sacct does not answer (log: $D/log/slurmdbd.log)"
    say "ready: cluster $CLUSTER, partition $PARTITION, node $(hostname -s) ($(node_state)), account $ACCOUNT"
    say "use it with: export SLURM_CONF=$CONF"
}

stop_daemon() {  # comm pidfile
    local pid
    pid=$(pid_of "$1" "$2") || { rm -f "$2"; return 0; }
    kill -TERM "$pid" 2>/dev/null || true
    local t0=$SECONDS
    while [[ -d /proc/$pid ]] && (( SECONDS - t0 < 30 )); do sleep 0.5; done
    if [[ -d /proc/$pid ]]; then kill -KILL "$pid" 2>/dev/null || true; fi
    rm -f "$2"
    say "stopped $1 (pid $pid)"
}

stop() {
    [[ -d $D ]] || { say "nothing to stop ($D does not exist)"; return 0; }
    if running slurmctld "$D/run/slurmctld.pid"; then
        # The jobs of this cluster end with it.
        local jobs
        jobs=$(squeue -h -o %i 2>/dev/null || true)
        [[ -n $jobs ]] && scancel $jobs 2>/dev/null || true
    fi
    stop_daemon slurmd "$D/run/slurmd.pid"
    stop_daemon slurmctld "$D/run/slurmctld.pid"
    stop_daemon slurmdbd "$D/run/slurmdbd.pid"
    stop_daemon mariadbd "$D/run/mariadbd.pid"
    stop_daemon munged "$D/munge/munged.pid"
    if [[ -L $ETC_LINK && $(readlink "$ETC_LINK") == "$CONF" ]]; then rm -f "$ETC_LINK"; fi
}

status() {
    local rc=0 pair comm pidfile pid
    for pair in munged:$D/munge/munged.pid mariadbd:$D/run/mariadbd.pid slurmdbd:$D/run/slurmdbd.pid \
                slurmctld:$D/run/slurmctld.pid slurmd:$D/run/slurmd.pid; do
        comm=${pair%%:*}; pidfile=${pair#*:}
        if pid=$(pid_of "$comm" "$pidfile"); then echo "$comm: running (pid $pid)"; else echo "$comm: not running"; rc=1; fi
    done
    if (( rc == 0 )); then echo "node $(hostname -s): $(node_state)"; fi
    return $rc
}

case ${1:-} in
    start) start ;;
    stop) stop ;;
    status) status ;;
    env) echo "export SLURM_CONF=$CONF" ;;
    *) echo "usage: $0 start|stop|status|env" >&2; exit 2 ;;
esac
