# The same sweep as a Kubernetes Indexed Job: each pod's completion index is
# its shard. Needs Kubernetes 1.29 or later (backoffLimitPerIndex is beta and
# on by default from 1.29; older clusters reject or ignore it), and a storage
# class that offers ReadWriteMany (NFS, CephFS, a cloud file share), since up
# to ten pods on different nodes write to the one volume. The image is built
# by docs/sharding/Containerfile.
#
#   kubectl apply -f docs/sharding/k8s-indexed-job.yaml
#   until kubectl get job/alvis-sweep -o jsonpath='{.status.conditions[?(@.status=="True")].type}' \
#       | grep -qE 'Complete|Failed'; do sleep 30; done     # returns on failure too
#   kubectl get job/alvis-sweep -o jsonpath='{.status.conditions[?(@.type=="Complete")].status}' | grep -q True
#   kubectl apply -f docs/sharding/k8s-merge-job.yaml
#   kubectl wait --for=condition=complete job/alvis-merge --timeout=10m && kubectl logs job/alvis-merge > sweep.md
#
# (`kubectl wait --for=condition=complete` alone would wait out its timeout
# when the Job fails.) A pod writes to a temporary name and renames it when
# alvis-tui has exited successfully, so a retried index never leaves a
# half-written shard behind. `completions` and the N of --shard must agree.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: alvis-shards
spec:
  accessModes: ["ReadWriteMany"]
  resources:
    requests:
      storage: 1Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: alvis-sweep
spec:
  completionMode: Indexed
  completions: 20
  parallelism: 10
  backoffLimitPerIndex: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: registry.example.org/alvis-tui:0.1.0 # built by docs/sharding/Containerfile
          command: ["/bin/sh", "-c"]
          args:
            - >-
              alvis-tui sweep
              --grid alvis.k_r=0.5,1,2,4,8 --grid alvis.eta=0.03,0.1,0.3 --grid alvis.p_minus=0.003,0.01,0.03,0.1
              --reps 20 --goals 500 --threads 2
              --shard "$JOB_COMPLETION_INDEX/20"
              > "/shards/sweep-$JOB_COMPLETION_INDEX.jsonl.part"
              && mv "/shards/sweep-$JOB_COMPLETION_INDEX.jsonl.part" "/shards/sweep-$JOB_COMPLETION_INDEX.jsonl"
          resources:
            requests:
              cpu: "2"
              memory: 64Mi
          volumeMounts:
            - name: shards
              mountPath: /shards
      volumes:
        - name: shards
          persistentVolumeClaim:
            claimName: alvis-shards
