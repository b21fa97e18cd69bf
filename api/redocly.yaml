# Redocly CLI configuration for api/openapi.yaml (`npm run lint:api`, part of `npm run check:contract`).
# The recommended rules at error severity (recommended-strict: a warning fails the lint too),
# every one on; a rule switched off or changed is listed below with its reason.
extends:
  - recommended-strict
telemetry: off
