#!/usr/bin/env bash
# A two-node Ray cluster on this one machine, and swarm-train --backend rllib sampling on both
# nodes.  Usage (from the repository root, with the venv active):
#
#     bash tools/ray_two_node_demo.sh OUT_DIR [TIMESTEPS]
#
# Runs inside a fresh network and PID namespace (unshare, as root): Ray's multi-node mode binds
# its servers to every interface, and in the namespace the only interface is loopback; `ray stop`
# then sees only this demo's processes.  The head node (`ray start --head`) and a second node
# (`ray start --address=...`) get one CPU each, and each env runner asks for one CPU, so Ray puts
# one runner on each node; timing.yml's env_runners list says where each one ran and what it
# sampled.
set -euo pipefail
out=${1:?usage: bash tools/ray_two_node_demo.sh OUT_DIR [TIMESTEPS]}
timesteps=${2:-400000}
mkdir -p "$out"
out=$(cd "$out" && pwd)
exec unshare --net --pid --fork --mount-proc bash -s "$out" "$timesteps" <<'INNER'
set -euo pipefail
out=$1 timesteps=$2
ip link set lo up
export RAY_USAGE_STATS_ENABLED=0 RAY_AUTH_MODE=disabled RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=1
trap 'ray stop --force >/dev/null 2>&1 || true' EXIT
ray start --head --node-ip-address=127.0.0.1 --port=6379 --num-cpus=1 --include-dashboard=false \
    --disable-usage-stats > "$out/head.log" 2>&1
ray start --address=127.0.0.1:6379 --node-ip-address=127.0.0.1 --num-cpus=1 --disable-usage-stats \
    > "$out/worker.log" 2>&1
for _ in $(seq 60); do  # until the second node has registered
    [ "$(ray status 2>/dev/null | grep -c '^ 1 node_')" -ge 2 ] && break
    sleep 1
done
ray status | tee "$out/ray_status.txt" | sed -n '1,12p'
swarm-train --backend rllib --ray-address 127.0.0.1:6379 --env-runners 2 --scenario four_nodes_10 \
    --timesteps "$timesteps" --seed 0 --out "$out/run" --no-progress 2>&1 | grep "swarm-train:" | tee "$out/train.log"
python - "$out/run/timing.yml" <<'PY'
import sys, yaml
timing = yaml.safe_load(open(sys.argv[1]))
for runner in timing["env_runners"]:
    print(f"env runner {runner['worker_index']} on node {runner['node_id'][:12]}: {runner['env_steps']} env-steps, "
          f"{runner['env_steps_per_s']} env-steps/s while sampling")
print("env-steps by node:", {node[:12]: steps for node, steps in timing["env_steps_by_node"].items()})
PY
INNER
