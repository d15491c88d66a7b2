# The merge of docs/sharding/k8s-indexed-job.yaml's shards, applied once that
# Job is Complete: one pod mounting the same claim, writing the table to the
# volume and to its log (`kubectl logs job/alvis-merge > sweep.md`). If a
# shard is missing or cut, merge names it and the pod fails.
apiVersion: batch/v1
kind: Job
metadata:
  name: alvis-merge
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.org/alvis-tui:0.1.0 # built by docs/sharding/Containerfile
          command: ["/bin/sh", "-c"]
          args:
            - >-
              alvis-tui merge /shards/sweep-*.jsonl > /shards/sweep.md
              && cat /shards/sweep.md
          volumeMounts:
            - name: shards
              mountPath: /shards
      volumes:
        - name: shards
          persistentVolumeClaim:
            claimName: alvis-shards
