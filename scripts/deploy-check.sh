#!/usr/bin/env bash
# Brings up docker-compose.yml with podman-compose (no Docker engine needed): PostgreSQL, the two
# API replicas and HEXAGLIDE_WORKERS workers (default 2); submits a study through one API, waits
# until a worker has finished it, reads it through the other API; then takes everything down
# (containers, network, the database volume). Then plays deploy/k8s with `podman kube play`:
# the Secret, one API replica and the three workers, against a database container; that part
# fails on Debian 12's podman 4.3 (the API cannot read its token file from the secret volume;
# docs/scaling.md says what podman 4.3 can and cannot express of the manifests).
#   scripts/deploy-check.sh [compose|kube|all]     (default all; exit 0 only if every part passes)
# Installs podman, podman-compose, runc and debootstrap from Debian if missing. Without a
# registry, the debian:bookworm-slim base is bootstrapped from the machine's Debian mirror (as
# ../shared/tools/container-check does). The images are built from the Dockerfiles, which
# compiles hexaglide once (23 min on the loaded 2-core machine of docs/scaling.md);
# DEPLOY_CHECK_BUILD=0 reuses localhost/hexaglide and localhost/hexaglide-postgres if they
# exist. Everything listens on 127.0.0.1 or on the podman network.
set -euo pipefail
cd "$(dirname "$0")/.."
what="${1:-all}"
project="hexaglide-deploy-check"
workers="${HEXAGLIDE_WORKERS:-2}"
log() { echo "deploy-check: $*"; }

need=()
for p in podman podman-compose runc debootstrap curl; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  log "installing ${need[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi

# runc (crun refuses a hybrid cgroup v1/v2 host), cgroupfs (no systemd needed), and ulimits no
# higher than this shell's and than podman build's own (raising them needs CAP_SYS_RESOURCE, which a
# sandbox may not give).
work="$(mktemp -d /tmp/hexaglide-deploy-check.XXXXXX)"
cat > "$work/containers.conf" <<EOF
[containers]
default_ulimits = ["nofile=$(ulimit -Sn):$(ulimit -Hn)", "nproc=4096:4096"]
[engine]
runtime = "runc"
cgroup_manager = "cgroupfs"
EOF
export CONTAINERS_CONF="$work/containers.conf"

if ! podman image exists docker.io/library/debian:bookworm-slim; then
  mirror=$(grep -hsE '^URIs:' /etc/apt/sources.list.d/debian.sources 2>/dev/null | awk '{print $2}' | grep -v security | head -1 || true)
  [ -n "$mirror" ] || mirror=$(grep -hsE '^deb ' /etc/apt/sources.list 2>/dev/null | awk '{print $2}' | grep -v security | head -1 || true)
  log "bootstrapping the debian:bookworm-slim base image from $mirror (about a minute)"
  root="$work/rootfs"
  debootstrap --variant=minbase bookworm "$root" "$mirror" >"$work/debootstrap.log" 2>&1 ||
    { tail -20 "$work/debootstrap.log" >&2; exit 1; }
  rm -rf "$root"/var/cache/apt/archives/*.deb
  tar -C "$root" -c . | podman import - docker.io/library/debian:bookworm-slim >/dev/null
  rm -rf "$root"
fi

token="deploy-check-$(od -An -N12 -tx1 /dev/urandom | tr -d ' \n')"
export HEXAGLIDE_API_TOKEN="$token"
export HEXAGLIDE_DB_PASSWORD="db-$(od -An -N12 -tx1 /dev/urandom | tr -d ' \n')"
export HEXAGLIDE_WORKERS="$workers"
compose() { podman-compose -p "$project" -f docker-compose.yml "$@"; }
kube_files=()
compose_down() {  # containers, network, named and anonymous volumes of this project
  local volumes
  volumes=$(podman ps -a --filter "label=io.podman.compose.project=$project" -q |
    xargs -r podman inspect --format '{{range .Mounts}}{{if eq .Type "volume"}}{{.Name}} {{end}}{{end}}' 2>/dev/null || true)
  compose down -v >/dev/null 2>&1 || true
  for v in $volumes; do podman volume rm -f "$v" >/dev/null 2>&1 || true; done
  podman network rm -f "${project}_default" >/dev/null 2>&1 || true
}
cleanup() {
  set +e
  if [ "$what" != kube ]; then compose_down; fi
  for f in "${kube_files[@]}"; do podman kube play --down "$f" >/dev/null 2>&1 || true; done
  if [ "$what" != compose ]; then
    podman rm -f "$project-db" >/dev/null 2>&1
    podman secret rm hexaglide >/dev/null 2>&1
    podman network rm -f "$project-kube" >/dev/null 2>&1
  fi
  rm -rf "$work"
}
trap cleanup EXIT

api() {  # METHOD PORT PATH [BODY]: prints the body, fails on an HTTP error
  local method=$1 port=$2 path=$3
  shift 3
  curl -fsS -X "$method" -H "Authorization: Bearer $token" -H 'Content-Type: application/json' \
    ${1:+--data "$1"} "http://127.0.0.1:$port$path"
}
wait_health() {  # PORT SECONDS
  for _ in $(seq 1 "$(( $2 * 2 ))"); do
    curl -fsS "http://127.0.0.1:$1/api/v1/health" >/dev/null 2>&1 && return 0
    sleep 0.5
  done
  return 1
}
study='{"preset": "paper-prototype", "tolerances": {"bar_length_mm": 0.2},
        "workspace": {"grid": {"x_mm": {"min": -20, "max": 20, "step": 10}, "y_mm": {"min": -20, "max": 20, "step": 10},
                               "z_mm": {"min": 278.256, "max": 278.256}}},
        "samples_per_pose": 50, "seed": 7, "threads": 1}'
run_job() {  # SUBMIT_PORT READ_PORT: a study submitted through one API, finished by a worker, read through the other
  local location state=""
  location=$(api POST "$1" /api/v1/studies "$study" | python3 -c 'import json,sys; print(json.load(sys.stdin)["location"])')
  for _ in $(seq 1 240); do
    state=$(api GET "$2" "$location" | python3 -c 'import json,sys; print(json.load(sys.stdin)["state"])')
    [ "$state" = queued ] || [ "$state" = running ] || break
    sleep 0.5
  done
  log "study $location submitted on :$1, read on :$2: $state"
  [ "$state" = succeeded ]
}

if [ "$what" = compose ] || [ "$what" = all ]; then
  ./scripts/vendor-web.sh
  # podman-compose 1.0.3 builds once per container (4 times here): build the two images once.
  t0=$(date +%s)
  if [ "${DEPLOY_CHECK_BUILD:-1}" = 0 ] && podman image exists localhost/hexaglide:latest &&
     podman image exists localhost/hexaglide-postgres:latest; then
    log "reusing the images localhost/hexaglide and localhost/hexaglide-postgres (DEPLOY_CHECK_BUILD=0)"
  else
    log "building the images"
    podman build -t localhost/hexaglide-postgres:latest deploy/postgres >"$work/build.log" 2>&1 &&
      podman build --format docker -t localhost/hexaglide:latest . >>"$work/build.log" 2>&1 ||
      { tail -40 "$work/build.log" >&2; log "FAIL: the images were not built"; exit 1; }
    log "images built in $(( $(date +%s) - t0 )) s"
  fi
  t0=$(date +%s)
  compose up -d --no-build >"$work/up.log" 2>&1 || { cat "$work/up.log" >&2; exit 1; }
  # podman-compose 1.0.3 exits 0 when a container does not start: every one must be running.
  running=$(podman ps --filter "label=io.podman.compose.project=$project" -q | wc -l)
  [ "$running" -eq $(( 3 + workers )) ] || { grep -B1 -A2 Error "$work/up.log" >&2; log "FAIL: $running of $(( 3 + workers )) containers running"; exit 1; }
  wait_health 8080 120 && wait_health 8081 60 || { cat "$work/up.log" >&2; podman ps -a >&2; compose logs >&2 || true; exit 1; }
  log "up in $(( $(date +%s) - t0 )) s: $(podman ps --filter "label=io.podman.compose.project=$project" --format '{{.Names}}' | sort | tr '\n' ' ')"
  n=$(podman ps --filter "label=io.podman.compose.project=$project" --filter "label=com.docker.compose.service=worker" -q | wc -l)
  [ "$n" -eq "$workers" ] || { log "FAIL: $n workers running, $workers asked for"; exit 1; }
  run_job 8080 8081
  run_job 8081 8080
  for c in $(podman ps --filter "label=io.podman.compose.project=$project" --filter "label=com.docker.compose.service=worker" --format '{{.Names}}'); do
    podman logs "$c" 2>&1 | head -2 | sed "s/^/deploy-check:   $c: /"
  done
  compose_down
  log "compose: OK"
fi

if [ "$what" = kube ] || [ "$what" = all ]; then
  # podman 4.3 plays the Secret (as a podman secret) and the Deployments; a Service is not
  # played by podman (it has no load balancer; the API pods are reached at their addresses on
  # the podman network). The database is one container started here on that network.
  for image in localhost/hexaglide:latest localhost/hexaglide-postgres:latest; do
    podman image exists "$image" || { log "kube: $image is missing: run '$0 compose' first (it builds the images)"; exit 1; }
  done
  net="$project-kube"
  podman network exists "$net" || podman network create "$net" >/dev/null
  podman run -d --name "$project-db" --network "$net" --network-alias db -e POSTGRES_PASSWORD="$HEXAGLIDE_DB_PASSWORD" \
    localhost/hexaglide-postgres:latest >/dev/null
  # podman 4.3 plays the Secret (deploy/k8s/secret.yaml's kind) but stores it as YAML, while its
  # secretKeyRef reader wants a JSON map of key to base64 value ("secret hexaglide is not valid
  # JSON"). So the Secret is played (to check that it plays), then replaced by the podman secret
  # of that form, with this check's values (secret.yaml's own are placeholders for a database
  # elsewhere).
  {
    echo "apiVersion: v1"
    echo "kind: Secret"
    echo "metadata: {name: hexaglide}"
    echo "type: Opaque"
    echo "stringData: {job-store: placeholder, api-tokens: placeholder}"
  } > "$work/secret.yaml"
  podman secret rm hexaglide >/dev/null 2>&1 || true
  podman kube play "$work/secret.yaml" >"$work/kube-secret.log" 2>&1 ||
    { log "kube: the Secret does not play:"; cat "$work/kube-secret.log" >&2; exit 1; }
  podman secret rm hexaglide >/dev/null
  python3 - "$work/secret.json" "postgresql://hexaglide:$HEXAGLIDE_DB_PASSWORD@db:5432/postgres" "$token" <<'PY'
import base64, json, sys
data = {"job-store": sys.argv[2], "api-tokens": sys.argv[3] + "\n"}
json.dump({k: base64.b64encode(v.encode()).decode() for k, v in data.items()}, open(sys.argv[1], "w"))
PY
  podman secret create hexaglide "$work/secret.json" >/dev/null
  log "kube: a Secret plays; the podman secret hexaglide made as podman 4.3's secretKeyRef reads it"
  # podman 4.3 publishes each containerPort on the host (Kubernetes does not): the API's two
  # replicas would both bind :8080 ("address already in use"), so one is played here.
  sed 's/^  replicas: 2$/  replicas: 1/' deploy/k8s/api.yaml > "$work/api.yaml"
  for f in "$work/api.yaml" deploy/k8s/worker.yaml; do
    kube_files+=("$f")
    podman kube play --network "$net" "$f" >"$work/kube-play.log" 2>&1 ||
      { log "kube: $f does not play:"; cat "$work/kube-play.log" >&2; exit 1; }
    log "kube: $f played: $(grep -c '^Pod:' "$work/kube-play.log") pod(s)"
  done
  podman ps -a --format '{{.Names}} {{.Status}}' | grep -E 'hexaglide-(api|worker)' | sed 's/^/deploy-check:   /'
  api_container=$(podman ps --format '{{.Names}}' | grep -E '^hexaglide-api-pod.*-api$' | head -1)
  api_ip=127.0.0.1  # the containerPort, published by podman
  log "kube: API container $api_container on $api_ip:8080"
  ok=""
  for _ in $(seq 1 60); do curl -fsS "http://$api_ip:8080/api/v1/health" >/dev/null 2>&1 && { ok=1; break; }; sleep 0.5; done
  if [ -z "$ok" ]; then
    log "FAIL: the kube API is not healthy: $(podman logs "$api_container" 2>&1 | tail -1)"
    podman exec "$(podman ps --format '{{.Names}}' | grep -E 'worker-pod-0-worker$')" true 2>/dev/null || true
    for c in $(podman ps -a --format '{{.Names}}' | grep -E '^hexaglide-worker-pod.*-worker$'); do
      log "  $c: $(podman logs "$c" 2>&1 | head -1)"
    done
    exit 1
  fi
  location=$(curl -fsS -X POST -H "Authorization: Bearer $token" -H 'Content-Type: application/json' --data "$study" \
    "http://$api_ip:8080/api/v1/studies" | python3 -c 'import json,sys; print(json.load(sys.stdin)["location"])')
  state=""
  for _ in $(seq 1 240); do
    state=$(curl -fsS -H "Authorization: Bearer $token" "http://$api_ip:8080$location" |
      python3 -c 'import json,sys; print(json.load(sys.stdin)["state"])')
    [ "$state" = queued ] || [ "$state" = running ] || break
    sleep 0.5
  done
  log "kube: study $location: $state"
  [ "$state" = succeeded ]
  log "kube: OK"
fi
