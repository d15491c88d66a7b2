# The same sweep as a Kubernetes Indexed Job: each pod's completion index is
# its shard. The shards land on a shared volume; when the Job has completed,
#
#   kubectl apply -f docs/sharding/k8s-indexed-job.yaml
#   kubectl wait --for=condition=complete job/alvis-sweep --timeout=2h
#   alvis-tui merge /mnt/alvis-shards/sweep-*.jsonl > sweep.md     # wherever the volume is mounted
#
# A pod writes to a temporary name and renames it when alvis-tui has exited
# successfully, so a retried index never leaves a half-written shard behind.
# `completions` and the N of --shard must agree.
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
          image: registry.example.org/alvis-tui:latest # any image with the alvis-tui binary on its PATH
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
