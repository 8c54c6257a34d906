#!/usr/bin/env bash
# The project's main job on the embedded default, run by `bash setup.sh run`: a short A3C3
# training run on a POC environment and its evaluation, then a 3 v 3 game of the heuristic team
# on the stand-in server in sync mode.
set -euo pipefail
build=$1
out=$(mktemp -d "${TMPDIR:-/tmp}/3dssl-run.XXXXXX")
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$out"
}
trap cleanup EXIT

echo "== A3C3 on poc/traffic, 2 workers, 2000 episodes (a demonstration, not a full run)"
"$build/learning/apps/ssl-train" experiments/poc_traffic.xml --quiet \
  --set budget.episodes=2000 --set workers.count=2 --set "output.dir=$out/traffic"
echo "== evaluating the trained policy over 100 episodes"
"$build/learning/apps/ssl-eval" "$out/traffic/policy.pol" --episodes 100 --seed 1

echo "== a 3 v 3 game on ssl-standin (sync mode, free loopback ports)"
"$build/server_bridge/standin/ssl-standin" --sync --agent-port 0 --server-port 0 2> "$out/server.log" &
pids+=($!)
for _ in $(seq 50); do grep -q "listening on" "$out/server.log" && break; sleep 0.1; done
ports=$(sed -n 's/.*agents \([0-9]*\), monitors \([0-9]*\).*/\1 \2/p' "$out/server.log" | head -1)
agent_port=${ports% *}
monitor_port=${ports#* }
for team in Home Away; do
  for unum in 1 2 3; do
    "$build/behaviors/ssl-agent" --host 127.0.0.1 --port "$agent_port" --team "$team" --unum "$unum" \
      --type $((unum - 1)) --sync --formation behaviors/data/formation_3v3.xml --log-level warn &
    pids+=($!)
    sleep 0.3  # Home joins first and becomes the left team
  done
done
sleep 3
# The trainer's kick-off (there is no automatic kick-off, protocol.md 9): one framed message.
exec 3<>"/dev/tcp/127.0.0.1/$monitor_port"
printf '\x00\x00\x00\x0e(kickOff Left)' >&3
sleep 30
exec 3>&-
kill -INT "${pids[0]}"
wait "${pids[0]}" 2>/dev/null || true
grep -E " at [0-9.]+ s|stopped after" "$out/server.log" | sed 's/^.*\[standin\] /   /' | head -20
echo "== done"
