# API replicas: HTTP only (--no-worker); every replica sees every job through the shared store.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: hexaglide-api
  labels: {app.kubernetes.io/name: hexaglide, app.kubernetes.io/component: api}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: hexaglide, app.kubernetes.io/component: api}
  template:
    metadata:
      labels: {app.kubernetes.io/name: hexaglide, app.kubernetes.io/component: api}
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001, runAsGroup: 10001}
      containers:
        - name: api
          image: hexaglide:latest
          args: ["serve", "--host", "0.0.0.0", "--port", "8080", "--no-worker", "--max-queued-jobs", "10000",
                 "--token-file", "/run/secrets/hexaglide/api-tokens", "--allowed-hosts", "*",
                 "--data-dir", "/tmp/hexaglide"]
          env:
            - name: HEXAGLIDE_JOB_STORE
              valueFrom: {secretKeyRef: {name: hexaglide, key: job-store}}
          ports:
            - {name: http, containerPort: 8080}
          readinessProbe:
            httpGet: {path: /api/v1/health, port: http}
            periodSeconds: 5
          livenessProbe:
            httpGet: {path: /api/v1/health, port: http}
            initialDelaySeconds: 10
            periodSeconds: 10
            failureThreshold: 3
          resources:
            requests: {cpu: 250m, memory: 256Mi}
            limits: {memory: 2Gi}
          volumeMounts:
            - {name: secrets, mountPath: /run/secrets/hexaglide, readOnly: true}
            - {name: scratch, mountPath: /tmp/hexaglide}
      volumes:
        - name: secrets
          secret: {secretName: hexaglide, optional: false, items: [{key: api-tokens, path: api-tokens}]}  # optional set: podman 4.3 kube play crashes without it
        - name: scratch
          emptyDir: {}
---
apiVersion: v1
kind: Service
metadata:
  name: hexaglide
  labels: {app.kubernetes.io/name: hexaglide}
spec:
  selector: {app.kubernetes.io/name: hexaglide, app.kubernetes.io/component: api}
  ports:
    - {name: http, port: 80, targetPort: http}
