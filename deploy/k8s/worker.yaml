# Workers: no HTTP; each claims jobs from the shared store under a lease (scale with
# `kubectl scale deployment/hexaglide-worker --replicas=N`). On SIGTERM a worker gives its
# running job back at once; if it is killed, the job is claimed again when its lease runs out.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: hexaglide-worker
  labels: {app.kubernetes.io/name: hexaglide, app.kubernetes.io/component: worker}
spec:
  replicas: 3
  selector:
    matchLabels: {app.kubernetes.io/name: hexaglide, app.kubernetes.io/component: worker}
  template:
    metadata:
      labels: {app.kubernetes.io/name: hexaglide, app.kubernetes.io/component: worker}
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001, runAsGroup: 10001}
      terminationGracePeriodSeconds: 30
      containers:
        - name: worker
          image: hexaglide:latest
          args: ["worker", "--threads", "1", "--lease-s", "15"]
          env:
            - name: HEXAGLIDE_JOB_STORE
              valueFrom: {secretKeyRef: {name: hexaglide, key: job-store}}
          resources:
            requests: {cpu: "1", memory: 512Mi}
            limits: {cpu: "1", memory: 2Gi}
