# A KubeRay RayCluster of the project's image (docker/Dockerfile): one head, which runs the drivers (`dacrt render
# --ray auto`, `dacrt compare --ray auto`) and no render tasks, and a group of render workers, each running the
# tasks of its CPUs. Needs the KubeRay operator v1.5.1 or newer (authOptions; Ray 2.60 as the image's).
#   kubectl apply -f docker/kubernetes/raycluster.yaml
#   kubectl exec -it deploy/... or submit a job: see docker/kubernetes/rayjob.yaml and the README ("Ray").
# Scenes: a driver reads its scene file and puts it into Ray's object store once; the workers get the bytes from
# there, so only the head needs the scene and the output folder (the volume `renders` at /data).
apiVersion: ray.io/v1
kind: RayCluster
metadata:
  name: dacrt
  labels:
    app.kubernetes.io/name: dacrt
spec:
  rayVersion: "2.60.0"
  authOptions:
    mode: token # KubeRay makes a Secret with a random token and gives it to every Ray container
  headGroupSpec:
    rayStartParams:
      num-cpus: "0" # the head schedules; render tasks go to the workers
      dashboard-host: "0.0.0.0"
    template:
      spec:
        securityContext:
          runAsUser: 10001 # the image's user `dacrt`
          runAsGroup: 10001
          fsGroup: 10001
        containers:
          - name: ray-head
            image: dacrt:latest # docker build -f docker/Dockerfile -t dacrt:latest . (push it where the cluster pulls)
            imagePullPolicy: IfNotPresent
            ports:
              - containerPort: 6379
                name: gcs-server
              - containerPort: 8265
                name: dashboard
              - containerPort: 10001
                name: client
            resources:
              requests:
                cpu: "2"
                memory: 4Gi
              limits:
                cpu: "2"
                memory: 4Gi
            volumeMounts:
              - name: renders
                mountPath: /data
        volumes:
          - name: renders
            persistentVolumeClaim:
              claimName: dacrt-renders
  workerGroupSpecs:
    - groupName: render
      replicas: 4
      minReplicas: 1
      maxReplicas: 16
      rayStartParams: {}
      template:
        spec:
          securityContext:
            runAsUser: 10001
            runAsGroup: 10001
          containers:
            - name: ray-worker
              image: dacrt:latest
              imagePullPolicy: IfNotPresent
              resources: # Ray takes num-cpus from the limit: 8 tasks of one CPU per worker
                requests:
                  cpu: "8"
                  memory: 8Gi
                limits:
                  cpu: "8"
                  memory: 8Gi
---
# Where the head keeps scenes and finished renders (/data/scenes, /data/renders).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: dacrt-renders
  labels:
    app.kubernetes.io/name: dacrt
spec:
  accessModes: ["ReadWriteOnce"]
  resources:
    requests:
      storage: 20Gi
