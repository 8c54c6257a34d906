#!/usr/bin/env bash
# Stops the players started by start.sh: only the PIDs in its PID file, never by name.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
PID_FILE=${SSL_PID_FILE:-$HERE/agents.pid}
[[ -f "$PID_FILE" ]] || { echo "kill.sh: no $PID_FILE" >&2; exit 0; }
while read -r pid; do
  [[ "$pid" =~ ^[0-9]+$ ]] || continue
  # Only our own ssl-agent: a PID reused by another program is left alone.
  if [[ -r /proc/$pid/cmdline ]] && tr '\0' ' ' < "/proc/$pid/cmdline" | grep -q "ssl-agent"; then
    kill "$pid" 2>/dev/null || true
  fi
done < "$PID_FILE"
rm -f "$PID_FILE"
echo "stopped the players listed in $PID_FILE"
