#!/usr/bin/env bash
# The peer benchmark in one command (see benches/peers/README.md):
#
#   benches/peers/run.sh
#
# Creates (once) a venv under target/peers-venv with OpenSim 4.6, MuJoCo and fmpy from PyPI,
# builds peer_timing and arm26-fmu with cargo (honours CARGO_TARGET_DIR), packages
# target/peers/Arm26.fmu, runs every peer on the 1 s reference flexion and prints one table,
# also written to target/peers/peers.md and target/peers/peers.csv (raw JSON per peer next
# to them). Not a test: it downloads packages on its first run.
#
# Environment (all optional):
#   PEERS_GRID=0.01            communication/comparison grid [s]
#   PEERS_REPEATS=21           timed repeats of the fast peers (median reported)
#   PEERS_OPENSIM_REPEATS=5    timed repeats of OpenSim (about 0.1 s per run)
#   PEERS_VENV=target/peers-venv
#   PEERS_PYTHON=python3       the interpreter the venv is made from
#   PEERS_SKIP="opensim mujoco fmpy"   peers to leave out
set -uo pipefail
export PYTHONDONTWRITEBYTECODE=1  # no __pycache__ in benches/peers

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
cd "$repo"
start=$(date +%s.%N)

out="$repo/target/peers"
venv="${PEERS_VENV:-$repo/target/peers-venv}"
grid="${PEERS_GRID:-0.01}"
repeats="${PEERS_REPEATS:-21}"
os_repeats="${PEERS_OPENSIM_REPEATS:-5}"
skip=" ${PEERS_SKIP:-} "
target_dir="${CARGO_TARGET_DIR:-$repo/target}"
mkdir -p "$out"
rm -f "$out"/{arm26,fmpy,opensim,mujoco}.json "$out"/*.pip.log "$out"/*.run.log

say() { printf '== %s\n' "$*" >&2; }

# --- Python packages ----------------------------------------------------------------------
if [ ! -x "$venv/bin/python" ]; then
    say "creating $venv"
    "${PEERS_PYTHON:-python3}" -m venv "$venv" || { echo "python3 -m venv failed" >&2; exit 1; }
    "$venv/bin/pip" install -q --disable-pip-version-check --upgrade pip >/dev/null 2>&1 || true
fi
pip_install() { # peer, pip arguments…: logs to $out/<peer>.pip.log, never aborts the run
    local peer="$1"; shift
    say "pip install $* ($peer)"
    if ! "$venv/bin/pip" install --disable-pip-version-check "$@" >"$out/$peer.pip.log" 2>&1; then
        echo "pip install $* failed (tail of $out/$peer.pip.log):" >&2
        tail -n 5 "$out/$peer.pip.log" >&2
        return 1
    fi
}
ok_fmpy=1 ok_opensim=1 ok_mujoco=1
pip_install fmpy numpy lxml attrs || ok_fmpy=0
[ $ok_fmpy = 1 ] && { pip_install fmpy --no-deps fmpy==0.3.32 || ok_fmpy=0; }
case "$skip" in *" opensim "*) ok_opensim=0 ;; *) pip_install opensim opensim==4.6 || ok_opensim=0 ;; esac
case "$skip" in *" mujoco "*) ok_mujoco=0 ;; *) pip_install mujoco mujoco==4.0.1 || ok_mujoco=0 ;; esac
case "$skip" in *" fmpy "*) ok_fmpy=0 ;; esac

# --- build and package --------------------------------------------------------------------
say "cargo build --release --bin arm26-fmu --example peer_timing (CARGO_TARGET_DIR=$target_dir)"
cargo build --release -q --bin arm26-fmu --example peer_timing || { echo "cargo build failed" >&2; exit 1; }
"$target_dir/release/arm26-fmu" --out "$out/Arm26.fmu" >&2 || { echo "packaging Arm26.fmu failed" >&2; exit 1; }

# --- the peers ----------------------------------------------------------------------------
say "Arm26 native and Arm26.fmu through arm26::master"
nice "$target_dir/release/examples/peer_timing" --fmu "$out/Arm26.fmu" --card "$out/arm26_card.json" \
    --grid "$grid" --repeats "$repeats" --rtols 1e-3,1e-4,1e-5,1e-6,1e-7,1e-8,1e-9,1e-10 \
    >"$out/arm26.json" || { echo "peer_timing failed" >&2; exit 1; }

py() { # peer, script, arguments…: the JSON line to $out/<peer>.json, the rest to <peer>.run.log
    local peer="$1"; shift
    say "$peer"
    local script="$1"; shift
    ( cd "$out" && nice "$venv/bin/python" "$here/$script" "$@" ) >"$out/$peer.stdout" 2>"$out/$peer.run.log"
    local rc=$?
    grep '^{' "$out/$peer.stdout" | tail -n 1 >"$out/$peer.json"
    grep -v '^{' "$out/$peer.stdout" >>"$out/$peer.run.log"; rm -f "$out/$peer.stdout"
    [ $rc = 0 ] || echo "$peer exited with $rc (see $out/$peer.run.log)" >&2
}
unavailable() { # peer, reason
    "$venv/bin/python" -c 'import json,sys; print(json.dumps({"peer": sys.argv[1], "available": False, "error": sys.argv[2]}))' \
        "$1" "$2" >"$out/$1.json"
}
if [ $ok_fmpy = 1 ]; then
    py fmpy fmpy_arm26.py "$out/Arm26.fmu" "$out/arm26_card.json" --grid "$grid" --repeats "$repeats" \
        --rtols 1e-3,1e-4,1e-5,1e-6,1e-7,1e-8,1e-9,1e-10
else unavailable fmpy "not installed (see $out/fmpy.pip.log) or skipped"; fi
if [ $ok_opensim = 1 ]; then
    py opensim opensim_arm.py "$out/arm26_card.json" --grid "$grid" --repeats "$os_repeats" \
        --accuracies 1e-3,1e-4,1e-5,1e-6,1e-7,CPodes:1e-5 --tight 1e-9
else unavailable opensim "not installed (see $out/opensim.pip.log) or skipped"; fi
if [ $ok_mujoco = 1 ]; then
    py mujoco mujoco_arm.py "$out/arm26_card.json" --grid "$grid" --repeats "$repeats"
else unavailable mujoco "not installed (see $out/mujoco.pip.log) or skipped"; fi

# --- the table ----------------------------------------------------------------------------
end=$(date +%s.%N)
"$venv/bin/python" "$here/report.py" "$out" --wall "$(awk "BEGIN{print $end - $start}")"
echo
echo "wrote $out/peers.md, $out/peers.csv (raw: $out/{arm26,fmpy,opensim,mujoco}.json)"
