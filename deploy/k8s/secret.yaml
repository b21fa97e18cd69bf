# The job database's URL and the API tokens. Replace the placeholders (or create the Secret with
#   kubectl create secret generic hexaglide --from-literal=job-store=postgresql://... \
#     --from-file=api-tokens=tokens.txt)
# The database is an existing PostgreSQL (12+); the service creates its one table on first start.
apiVersion: v1
kind: Secret
metadata:
  name: hexaglide
  labels: {app.kubernetes.io/name: hexaglide}
type: Opaque
stringData:
  job-store: postgresql://hexaglide:CHANGE-ME@postgres.example.internal:5432/hexaglide?sslmode=require
  api-tokens: |
    CHANGE-ME-a-token-of-16-or-more-characters
