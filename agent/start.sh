#!/usr/bin/env bash
# Starts the 11 players of a team against a server: agent/start.sh HOST [PORT] [TEAM]
# Hetero types within the league's quotas (at most 7 of one type, at least 3 types, at most 9 of
# any two types combined): 1 goalie of type 0, then 4x type 0, 2x type 1, 2x type 2, 1x type 3,
# 1x type 4. The PIDs go to agent/agents.pid (or $SSL_PID_FILE); agent/kill.sh stops them.
# SSL_AGENT_FLAGS adds options to every player (e.g. "--sync" for a sync-mode server, or
# "--policy FILE"); SSL_AGENT and SSL_LOG_DIR choose the binary and the log folder.
set -euo pipefail
HOST=${1:?usage: start.sh HOST [PORT] [TEAM]}
PORT=${2:-3100}
TEAM=${3:-3dSSL}
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(dirname "$HERE")
AGENT=${SSL_AGENT:-}
if [[ -z "$AGENT" ]]; then
  for candidate in "$ROOT"/build/release/behaviors/ssl-agent "$ROOT"/build/*/behaviors/ssl-agent; do
    if [[ -x "$candidate" ]]; then AGENT=$candidate; break; fi
  done
fi
[[ -x "$AGENT" ]] || { echo "start.sh: no ssl-agent binary found (set SSL_AGENT)" >&2; exit 1; }
PID_FILE=${SSL_PID_FILE:-$HERE/agents.pid}
LOG_DIR=${SSL_LOG_DIR:-$HERE/logs}
mkdir -p "$LOG_DIR"
if [[ -s "$PID_FILE" ]]; then
  echo "start.sh: $PID_FILE exists; run kill.sh first" >&2
  exit 1
fi
TYPES=(0 0 0 0 0 1 1 2 2 3 4)
: > "$PID_FILE"
for unum in $(seq 1 11); do
  type=${TYPES[$((unum - 1))]}
  # shellcheck disable=SC2086  # the flags are words on purpose
  "$AGENT" --host "$HOST" --port "$PORT" --team "$TEAM" --unum "$unum" --type "$type" ${SSL_AGENT_FLAGS:-} \
    --log-file "$LOG_DIR/agent_${TEAM}_${unum}.log" >/dev/null 2>&1 &
  echo $! >> "$PID_FILE"
  sleep 0.2  # the server handles connections one at a time; a burst can time out
done
echo "started 11 players of $TEAM on $HOST:$PORT (PIDs in $PID_FILE)"
