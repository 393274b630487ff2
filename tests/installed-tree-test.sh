#!/usr/bin/env bash
# Installs the build into a fresh prefix and plays the default fetch with the
# installed simserver, agentd and teacher-bot, each on its installed default
# data (nothing from the source or build tree): the criterion must be met.
# Usage: installed-tree-test.sh BUILD_DIR
set -euo pipefail
build=$1
prefix=$(mktemp -d -t fetchworld-install.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -rf "$prefix"
}
trap cleanup EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
bin=$prefix/bin
for exe in simserver agentd pln-query teacher-bot scripted-demo; do
  [ -x "$bin/$exe" ] || { echo "FAIL: $bin/$exe not installed"; exit 1; }
done
src=$(cd "$(dirname "$0")/.." && pwd)
for data in agent/data teacher/curricula simserver/worlds; do
  if grep -q -a -F "$src/$data" "$bin"/*; then
    echo "FAIL: an installed binary names the source's $data"
    exit 1
  fi
done
"$bin/agentd" --help | grep -q -F "$prefix/share/fetchworld/agent/agent.json" ||
  { echo "FAIL: agentd's default configuration is not the installed one"; exit 1; }
out=$prefix/run
mkdir -p "$out"
"$bin/simserver" --port 0 --lockstep --speed max --wait-clients 2 --seed 1 --log-level warn \
  >"$out/server.out" 2>"$out/server.err" &
pids+=($!)
for _ in $(seq 200); do grep -q "listening on" "$out/server.out" && break; sleep 0.05; done
port=$(sed -n 's/^listening on .*:\([0-9]*\)$/\1/p' "$out/server.out")
[ -n "$port" ] || { echo "FAIL: simserver did not start"; cat "$out/server.err"; exit 1; }
"$bin/agentd" --port "$port" --seed 1 --log-level warn >"$out/agent.out" 2>"$out/agent.err" &
pids+=($!)
if ! timeout 120 "$bin/teacher-bot" --port "$port" --seed 1 --log-level warn >"$out/summary.json"; then
  echo "FAIL: teacher-bot failed"; cat "$out/summary.json"; exit 1
fi
grep -q '"criterion_met":true' "$out/summary.json" ||
  { echo "FAIL: criterion not met with the installed tree"; cat "$out/summary.json"; exit 1; }
echo "installed tree: the default fetch met its criterion"
