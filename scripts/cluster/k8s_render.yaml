# One smoothrt render split over a Kubernetes Indexed Job (README "Splitting
# a render across machines"): pod K of TILES renders band K of the image
# (`render --tile K/TILES`, K = JOB_COMPLETION_INDEX, the same mapping as
# every other --tile), writing its part and placement record to a shared
# volume; the stitch Job waits for every record, then joins the parts.
#
#   kubectl apply -f k8s_render.yaml
#   kubectl wait --for=condition=complete job/smoothrt-stitch --timeout=1h
#
# Edit TILES together with `completions`, the image, the claim and the
# render arguments. The claim must be ReadWriteMany (NFS, CephFS, EFS ...)
# and hold the scene at /data/scene.json.
apiVersion: batch/v1
kind: Job
metadata:
  name: smoothrt-render
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimitPerIndex: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: render
          image: smoothrt:latest
          env:
            - name: TILES
              value: "8"
          command: ["sh", "-c"]
          args:
            - >-
              mkdir -p /data/parts &&
              smoothrt render /data/scene.json --width 1920 --height 1080 --quiet
              --tile "$JOB_COMPLETION_INDEX/$TILES"
              -o "/data/parts/tile_$JOB_COMPLETION_INDEX.png"
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: smoothrt-data
---
apiVersion: batch/v1
kind: Job
metadata:
  name: smoothrt-stitch
spec:
  completions: 1
  backoffLimit: 2
  activeDeadlineSeconds: 86400
  template:
    spec:
      restartPolicy: Never
      initContainers:
        # A part's record is written after its image, so every record there
        # means every part is complete.
        - name: wait-for-parts
          image: smoothrt:latest
          env:
            - name: TILES
              value: "8"
          command: ["sh", "-c"]
          args:
            - >-
              until [ "$(ls /data/parts/tile_*.png.json 2>/dev/null | wc -l)" -ge "$TILES" ];
              do sleep 10; done
          volumeMounts:
            - name: data
              mountPath: /data
      containers:
        - name: stitch
          image: smoothrt:latest
          env:
            - name: TILES
              value: "8"
          command: ["sh", "-c"]
          args:
            - >-
              k=0; set --;
              while [ "$k" -lt "$TILES" ]; do set -- "$@" "/data/parts/tile_$k.png"; k=$((k + 1)); done;
              smoothrt stitch "$@" -o /data/out.png
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: smoothrt-data
