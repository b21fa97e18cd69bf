# Redocly CLI configuration for api/openapi.yaml (`npm run lint:api`, part of `npm run check:contract`).
# The recommended rules at error severity (recommended-strict: a warning fails the lint too),
# every one on; a rule switched off or changed is listed below with its reason.
extends:
  - recommended-strict
telemetry: off
rules:
  # The project has not chosen a licence (package.json: UNLICENSED); an info.license entry would
  # claim one. Switch this back on when it has.
  info-license: off
