# kubectl apply -k deploy/k8s   (after editing secret.yaml or creating the Secret yourself)
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - secret.yaml
  - api.yaml
  - worker.yaml
