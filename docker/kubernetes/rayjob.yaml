# One render as a KubeRay RayJob on the RayCluster `dacrt` of raycluster.yaml (clusterSelector): KubeRay runs
# `ray job submit` with this entrypoint, which runs on the head as the job's driver; `--ray auto` joins that
# cluster ($RAY_ADDRESS) and the render's 64 sample ranges run as Ray tasks on the render workers, retried
# elsewhere when a worker pod goes. The merged EXR, statistics and preview land in the head's /data/renders.
#   kubectl cp bunny.glb <head pod>:/data/scenes/bunny.glb && kubectl apply -f docker/kubernetes/rayjob.yaml
#   kubectl logs -f job/dacrt-bunny-4k   (the submitter's log: the driver's output)
# The same from a shell that reaches the dashboard (kubectl port-forward svc/dacrt-head-svc 8265), with the
# cluster's token in RAY_AUTH_TOKEN and RAY_AUTH_MODE=token:
#   ray job submit --address http://127.0.0.1:8265 -- dacrt render /data/scenes/bunny.glb --ray auto --tasks 64 ...
apiVersion: ray.io/v1
kind: RayJob
metadata:
  name: dacrt-bunny-4k
  labels:
    app.kubernetes.io/name: dacrt
spec:
  clusterSelector:
    ray.io/cluster: dacrt
  entrypoint: >-
    dacrt render /data/scenes/bunny.glb --ray auto --tasks 64 --width 3840 --height 2160 --spp 1024
    --environment 1 --method ours --out /data/renders/bunny-4k.exr --stats /data/renders/bunny-4k.json
    --preview /data/renders/bunny-4k.png
  submissionMode: K8sJobMode
  activeDeadlineSeconds: 86400
