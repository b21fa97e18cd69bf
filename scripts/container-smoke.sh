#!/usr/bin/env bash
# Builds the Dockerfile with ../shared/tools/container-check (podman; no Docker engine needed),
# then runs the image's server (as the image's CMD does, on a spare port) and checks from outside:
# the HEALTHCHECK command, GET /api/v1/health, that the API refuses a request without the token,
# and a small study job to completion with it. The image binds 0.0.0.0, so the server needs an
# API token: this script makes a random one and passes it in HEXAGLIDE_API_TOKEN.
set -euo pipefail
cd "$(dirname "$0")/.."
check="${CONTAINER_CHECK:-../shared/tools/container-check}"
tag="${1:-localhost/hexaglide:smoke}"
port="${SMOKE_PORT:-18480}"
command -v curl >/dev/null || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq curl >/dev/null; }
command -v xmllint >/dev/null || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libxml2-utils >/dev/null; }

./scripts/vendor-web.sh
"$check" build . "$tag" -- --format docker   # docker format keeps the HEALTHCHECK

# container-check runs the image read-only, with the host's /dev bound in: keep the data in /dev/shm.
data="/dev/shm/hexaglide-smoke-$$"
token="smoke-$(od -An -N16 -tx1 /dev/urandom | tr -d ' \n')"
"$check" run "$tag" "HEXAGLIDE_API_TOKEN=$token /opt/hexaglide/bin/hexaglide serve --host 0.0.0.0 --port $port --data-dir $data" \
  > /tmp/hexaglide-smoke-server.log 2>&1 &
runner=$!
stop_server() {
  pkill -TERM -f "hexaglide serve --host 0.0.0.0 --port $port " 2>/dev/null || true
  wait "$runner" 2>/dev/null || true
  rm -rf "$data"
}
trap stop_server EXIT

base="http://127.0.0.1:$port"
for _ in $(seq 1 100); do curl -fsS "$base/api/v1/health" >/dev/null 2>&1 && break; sleep 0.2; done
health=$(curl -fsS "$base/api/v1/health") || { cat /tmp/hexaglide-smoke-server.log >&2; exit 1; }
echo "smoke: health: $health"
"$check" run "$tag" "/opt/hexaglide/bin/hexaglide health --port $port" >/dev/null
echo "smoke: HEALTHCHECK command passes"
page=$(curl -fsS "$base/")
grep -q "Hexaglide design service" <<<"$page"
plotly=$(cd "$(dirname "$0")/../web/vendor" && ls plotly-cartesian-*.min.js)
curl -fsS -o /dev/null "$base/vendor/$plotly"
echo "smoke: page and vendored plotting library served"

unauthorized=$(curl -sS -o /dev/null -w '%{http_code}' "$base/api/v1/studies")
[ "$unauthorized" = 401 ] || { echo "smoke: GET /api/v1/studies without the token gave $unauthorized, not 401" >&2; exit 1; }
echo "smoke: the API refuses a request without the token (401)"
auth="Authorization: Bearer $token"
location=$(curl -fsS -D - -o /dev/null -H "$auth" -H 'Content-Type: application/json' --data @examples/study-request.json \
  "$base/api/v1/studies" | tr -d '\r' | awk -F': ' 'tolower($1)=="location"{print $2}')
[ -n "$location" ] || { echo "smoke: POST /api/v1/studies gave no Location" >&2; exit 1; }
for _ in $(seq 1 300); do
  state=$(curl -fsS -H "$auth" "$base$location" | grep -o '"state":"[a-z]*"' | head -1 | cut -d'"' -f4)
  [ "$state" = queued ] || [ "$state" = running ] || break
  sleep 0.2
done
[ "$state" = succeeded ] || { echo "smoke: study ended $state" >&2; exit 1; }
echo "smoke: study $location succeeded"
# ---- issue 17: a design check from a mounted directory, as the image's non-root user ----
# container-check has no -v: a host directory bound onto the image root's empty /mnt stands for the
# mounted "$PWD" (/data in docs/check.md), and setpriv drops to the image's user as `docker run` does
# (container-check itself runs as root and applies no USER). The check does not use HTTP.
ci_dir="/tmp/hexaglide-ci-$$"
ci_server_pid=""
ci_root=""
stop_ci() {
  if [ -n "$ci_server_pid" ]; then  # the server in the session setsid started (its group id is its pid)
    pkill -TERM -g "$ci_server_pid" -x hexaglide 2>/dev/null || true
    wait "$ci_server_pid" 2>/dev/null || true
  fi
  if [ -n "$ci_root" ]; then umount "$ci_root/mnt" 2>/dev/null || true; podman image unmount "$tag" >/dev/null 2>&1 || true; fi
  rm -rf "$ci_dir"
  stop_server
}
trap stop_ci EXIT
mkdir -p "$ci_dir"
ci_root=$(podman image mount "$tag" | tail -1)
mount --bind "$ci_dir" "$ci_root/mnt"
cp examples/check/prototype-budget.json examples/check/prototype-0.1mm-budget.json \
   examples/paper-prototype.geometry.json "$ci_dir/"
ci_uid=$("$check" run "$tag" "id -u hexaglide"); ci_gid=$("$check" run "$tag" "id -g hexaglide")
as_user="setpriv --reuid=$ci_uid --regid=$ci_gid --clear-groups"
hg=/opt/hexaglide/bin/hexaglide
check_args="--budget /mnt/prototype-budget.json --geometry /mnt/paper-prototype.geometry.json --junit /mnt/report.xml"
# 1. A mount the user cannot write (root's, mode 755): exit 2 before any computing, saying why.
chown root:root "$ci_dir"; chmod 755 "$ci_dir"
set +e
out=$("$check" run "$tag" "$as_user $hg check $check_args" 2>&1); rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "cannot write the JUnit report" <<<"$out" \
  || { echo "smoke: unwritable mount gave exit $rc: $out" >&2; exit 1; }
echo "smoke: check on a read-only mount: exit 2, $(grep -o "cannot write the JUnit report[^(]*" <<<"$out")"
# 2. A writable mount: the prototype budget passes (exit 0); the report is valid JUnit XML.
chown "$ci_uid:$ci_gid" "$ci_dir"
t0=$(date +%s%N)
"$check" run "$tag" "$as_user $hg check $check_args" >/tmp/hexaglide-smoke-check.txt \
  || { cat /tmp/hexaglide-smoke-check.txt >&2; echo "smoke: prototype budget did not pass" >&2; exit 1; }
echo "smoke: check of the prototype budget passed in $(( ($(date +%s%N) - t0) / 1000000 )) ms (container-check run included)"
[ "$(stat -c %u "$ci_dir/report.xml")" = "$ci_uid" ]
xmllint --noout --schema tests/data/jenkins-junit.xsd "$ci_dir/report.xml"
grep -q 'failures="0"' "$ci_dir/report.xml"
echo "smoke: JUnit report written by uid $ci_uid, valid against tests/data/jenkins-junit.xsd, $(grep -c '<testcase ' "$ci_dir/report.xml") test cases"
# 3. The 0.1 mm budget fails (exit 1) and the report says by how much.
set +e
"$check" run "$tag" "$as_user $hg check --budget /mnt/prototype-0.1mm-budget.json --geometry /mnt/paper-prototype.geometry.json --junit /mnt/report-0.1mm.xml" >/dev/null; rc=$?
set -e
[ "$rc" -eq 1 ] || { echo "smoke: the 0.1 mm budget gave exit $rc, expected 1" >&2; exit 1; }
xmllint --noout --schema tests/data/jenkins-junit.xsd "$ci_dir/report-0.1mm.xml"
grep -o 'message="[^"]*broken by[^"]*"' "$ci_dir/report-0.1mm.xml" | head -1 | sed 's/^/smoke: 0.1 mm budget: exit 1, /'
# 4. The service as a CI service container (non-root, 0.0.0.0, token in the environment): healthy
#    within 2 s of the server process starting (stamped inside the image, so container-check's own
#    podman calls are not counted; the total from the host is printed too).
ci_port=$((port + 1))
mkdir -p "$ci_dir/data"; chown "$ci_uid:$ci_gid" "$ci_dir/data"
t0=$(date +%s%N)
setsid "$check" run "$tag" "date +%s%N > /mnt/serve-start-ns && HEXAGLIDE_API_TOKEN=smoke-ci-token-0123456789abcdef exec $as_user $hg serve --host 0.0.0.0 --port $ci_port --data-dir /mnt/data" \
  > /tmp/hexaglide-smoke-ci-server.log 2>&1 &
ci_server_pid=$!
t_ready=""
for _ in $(seq 1 1000); do
  if curl -fsS -H "Authorization: Bearer smoke-ci-token-0123456789abcdef" "http://127.0.0.1:$ci_port/api/v1/health" >/dev/null 2>&1; then
    t_ready=$(date +%s%N); break
  fi
  sleep 0.02
done
[ -n "$t_ready" ] || { cat /tmp/hexaglide-smoke-ci-server.log >&2; echo "smoke: CI service container never healthy" >&2; exit 1; }
ready_ms=$(( (t_ready - $(cat "$ci_dir/serve-start-ns")) / 1000000 ))
echo "smoke: service container healthy ${ready_ms} ms after the server started (target 2000 ms; $(( (t_ready - t0) / 1000000 )) ms from the host, container-check's podman calls included)"
[ "$ready_ms" -le "${SMOKE_READY_LIMIT_MS:-2000}" ] || { echo "smoke: service took ${ready_ms} ms to be healthy, over 2 s" >&2; exit 1; }
echo "smoke: passed"
