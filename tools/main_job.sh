#!/usr/bin/env bash
# The project's main job on the embedded default, run by `bash setup.sh run`: a short A3C3
# training run on a POC environment, its evaluation, and a short game on the stand-in server.
set -euo pipefail
build=$1
out=$(mktemp -d "${TMPDIR:-/tmp}/3dssl-run.XXXXXX")
trap 'rm -rf "$out"' EXIT

echo "== A3C3 on poc/traffic, 2 workers, 2000 episodes (a demonstration, not a full run)"
"$build/learning/apps/ssl-train" experiments/poc_traffic.xml --quiet \
  --set budget.episodes=2000 --set workers.count=2 --set "output.dir=$out/traffic"
echo "== evaluating the trained policy over 100 episodes"
"$build/learning/apps/ssl-eval" "$out/traffic/policy.pol" --episodes 100 --seed 1

echo "== ssl-standin: start on free loopback ports, then stop (the team that plays on it lands with the agent)"
"$build/server_bridge/standin/ssl-standin" --agent-port 0 --server-port 0 --sync &
server=$!
sleep 1
kill -INT "$server"
wait "$server"
echo "== done"
