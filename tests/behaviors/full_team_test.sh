#!/usr/bin/env bash
# A full team started by agent/start.sh joins a stand-in in sync mode and plays: all 11 players
# connect, the server keeps stepping (a joining agent that waited to hear something before its
# first (syn) would freeze a sync-mode server), none disconnects, and agent/kill.sh stops
# exactly the players it started.
#   full_team_test.sh SSL_STANDIN SSL_AGENT REPO_ROOT
set -euo pipefail
standin=$1 agent=$2 root=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/3dssl-team.XXXXXX")
server_pid=
cleanup() {
  SSL_PID_FILE="$work/agents.pid" bash "$root/agent/kill.sh" >/dev/null 2>&1 || true
  [[ -n "$server_pid" ]] && kill "$server_pid" 2>/dev/null || true
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
# A failure shows the server's last lines and what any player logged as an error or its end
# (a sanitizer report included), since the work directory goes with the cleanup.
fail() {
  echo "FAIL: $*" >&2
  tail -20 "$work/server.log" >&2 || true
  for log in "$work"/logs/*.log; do
    [[ -f $log ]] || continue
    grep -hE "critical|error|Sanitizer|runtime error|ended:" "$log" | tail -5 | sed "s|^|$(basename "$log"): |" >&2 || true
  done
  for report in "$work"/logs/sanitizer.*; do
    [[ -f $report ]] && head -30 "$report" >&2
  done
  exit 1
}

"$standin" --sync --agent-port 0 --server-port 0 2> "$work/server.log" &
server_pid=$!
for _ in $(seq 100); do grep -q "listening on" "$work/server.log" 2>/dev/null && break; sleep 0.1; done
ports=$(sed -n 's/.*agents \([0-9]*\), monitors \([0-9]*\).*/\1 \2/p' "$work/server.log" | head -1)
[[ -n "$ports" ]] || fail "the stand-in did not report its ports"
agent_port=${ports% *}
monitor_port=${ports#* }

# start.sh sends the players' own output to /dev/null, as a competition wants; a sanitizer
# build's reports go to files here instead.
mkdir -p "$work/logs"
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}log_path=$work/logs/sanitizer"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:+$UBSAN_OPTIONS:}log_path=$work/logs/sanitizer"
SSL_AGENT=$agent SSL_PID_FILE="$work/agents.pid" SSL_LOG_DIR="$work/logs" SSL_AGENT_FLAGS="--sync" \
  bash "$root/agent/start.sh" 127.0.0.1 "$agent_port" Team
mapfile -t pids < "$work/agents.pid"
[[ ${#pids[@]} -eq 11 ]] || fail "start.sh wrote ${#pids[@]} PIDs, not 11"

for _ in $(seq 150); do
  [[ $(grep -c "agent connected" "$work/server.log") -ge 11 ]] && break
  sleep 0.1
done
[[ $(grep -c "agent connected" "$work/server.log") -ge 11 ]] || fail "not every player connected"
# Kick-off from the trainer port (there is no automatic kick-off): one framed message.
exec 3<>"/dev/tcp/127.0.0.1/$monitor_port"
printf '\x00\x00\x00\x0e(kickOff Left)' >&3
sleep 20
exec 3>&-
for pid in "${pids[@]}"; do
  kill -0 "$pid" 2>/dev/null || fail "player $pid is gone"
done
if grep -q " left" "$work/server.log"; then fail "a player disconnected"; fi

SSL_PID_FILE="$work/agents.pid" bash "$root/agent/kill.sh"
for _ in $(seq 50); do
  alive=0
  for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
  [[ $alive -eq 0 ]] && break
  sleep 0.1
done
[[ $alive -eq 0 ]] || fail "kill.sh left players running"
kill -INT "$server_pid"
wait "$server_pid" || true
server_pid=
cycles=$(sed -n 's/.*stopped after \([0-9]*\) cycles.*/\1/p' "$work/server.log")
[[ -n "$cycles" ]] || fail "the stand-in did not report its cycles"
echo "11 players joined in sync mode; the server stepped $cycles cycles in 20 s of wall time"
grep -E "PlayOn|KickOff" "$work/server.log" | head -3 | sed 's/^.*\[standin\] /  /'
# 5 s of game time at least: the sync-mode server never waited on a silent player for long.
[[ $cycles -ge 250 ]] || fail "only $cycles cycles: the server stalled"
grep -l "critical" "$work"/logs/*.log >/dev/null 2>&1 && fail "a player logged a critical error"
echo "PASS"
