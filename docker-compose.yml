# The Hexaglide service on a shared PostgreSQL job store (issue 16; docs/scaling.md):
# two API replicas without workers, workers that run the jobs, one database.
#   ./scripts/vendor-web.sh
#   HEXAGLIDE_API_TOKEN=<16+ chars> HEXAGLIDE_DB_PASSWORD=<secret> docker compose up --scale worker=3
#   (podman-compose: HEXAGLIDE_WORKERS=3 podman-compose up; scripts/deploy-check.sh runs it)
# The APIs answer on http://127.0.0.1:8080/ and :8081/ (both see every job; each token its own).
# Every image is built FROM debian:bookworm-slim (the database from Debian's postgresql package).
x-hexaglide: &hexaglide
  build: .
  image: hexaglide
  restart: unless-stopped
  depends_on:
    db:
      condition: service_healthy
  environment:
    HEXAGLIDE_JOB_STORE: postgresql://hexaglide:${HEXAGLIDE_DB_PASSWORD:?set HEXAGLIDE_DB_PASSWORD}@db:5432/postgres
    HEXAGLIDE_API_TOKEN: ${HEXAGLIDE_API_TOKEN:?set HEXAGLIDE_API_TOKEN (16+ characters)}

services:
  db:
    build: deploy/postgres
    image: hexaglide-postgres
    restart: unless-stopped
    environment:
      POSTGRES_PASSWORD: ${HEXAGLIDE_DB_PASSWORD:?set HEXAGLIDE_DB_PASSWORD}
    volumes:
      - jobs-db:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-h", "127.0.0.1", "-U", "hexaglide", "-d", "postgres"]
      interval: 2s
      timeout: 5s
      retries: 30

  # Two API replicas as two services, one host port each (a port range shared by replicas is a
  # Docker Compose feature that podman refuses: "host and container port ranges have different
  # lengths").
  api:
    <<: *hexaglide
    command: &api-command ["serve", "--host", "0.0.0.0", "--port", "8080", "--no-worker", "--max-queued-jobs", "10000",
                           "--data-dir", "/var/lib/hexaglide"]
    ports:
      - "127.0.0.1:8080:8080"

  api-2:
    <<: *hexaglide
    command: *api-command
    ports:
      - "127.0.0.1:8081:8080"

  worker:
    <<: *hexaglide
    command: ["worker", "--threads", "1"]
    # No HTTP: the API's health check does not apply; a dead worker's jobs are claimed again.
    healthcheck:
      disable: true
    stop_grace_period: 30s
    deploy:
      replicas: ${HEXAGLIDE_WORKERS:-2}  # docker compose: also --scale worker=N (podman-compose 1.0.3 ignores --scale)

volumes:
  jobs-db:
