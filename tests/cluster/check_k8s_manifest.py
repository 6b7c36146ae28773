#!/usr/bin/env python3
"""ctest cluster.k8s_manifest: scripts/cluster/k8s_render.yaml, checked
without a cluster. Parses the YAML, checks the fields the Indexed Job needs
(kind Job, completionMode Indexed, completions = TILES, the render command
passing JOB_COMPLETION_INDEX to --tile, a shared volume for the parts, a
stitch Job on the same claim), then dry-runs the containers' commands here:
each index's render with JOB_COMPLETION_INDEX set as Kubernetes sets it, the
stitch Job's wait and join, and compares the result with a one-process render.

    check_k8s_manifest.py SMOOTHRT_BINARY SOURCE_DIR
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import yaml


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def expect(condition, message):
    if not condition:
        fail(message)


def container_env(container):
    return {e["name"]: str(e["value"]) for e in container.get("env", [])}


def claim_of(pod_spec, container):
    mounts = {m["name"]: m["mountPath"] for m in container.get("volumeMounts", [])}
    for v in pod_spec.get("volumes", []):
        if v["name"] in mounts and "persistentVolumeClaim" in v:
            return v["persistentVolumeClaim"]["claimName"], mounts[v["name"]]
    return None, None


def shell_of(container):
    """The container's command as one `sh -c` script."""
    command = container.get("command", []) + container.get("args", [])
    expect(command[:2] == ["sh", "-c"] and len(command) == 3,
           container["name"] + ": expected command [sh, -c] and one script in args")
    return command[2]


def main():
    binary, source = sys.argv[1], os.path.abspath(sys.argv[2])
    path = os.path.join(source, "scripts/cluster/k8s_render.yaml")
    docs = [d for d in yaml.safe_load_all(open(path)) if d]
    jobs = {d["metadata"]["name"]: d for d in docs}
    expect(all(d["kind"] == "Job" and d["apiVersion"] == "batch/v1" for d in docs),
           "every document is a batch/v1 Job")
    render = next((d for d in docs if d["spec"].get("completionMode") == "Indexed"), None)
    expect(render is not None, "no Job with completionMode: Indexed")
    stitch = next((d for d in docs if d is not render), None)
    expect(stitch is not None, "no stitch Job beside the Indexed Job")

    spec = render["spec"]
    pod = spec["template"]["spec"]
    expect(pod["restartPolicy"] in ("Never", "OnFailure"), "restartPolicy must be Never/OnFailure")
    (container,) = pod["containers"]
    env = container_env(container)
    tiles = int(env["TILES"])
    expect(spec["completions"] == tiles, "completions %s != TILES %d" % (spec["completions"], tiles))
    expect(1 <= spec.get("parallelism", 1) <= tiles, "parallelism outside 1..completions")
    script = shell_of(container)
    expect(re.search(r'--tile "?\$\{?JOB_COMPLETION_INDEX\}?/\$\{?TILES\}?"?', script),
           "the render command must pass --tile $JOB_COMPLETION_INDEX/$TILES: " + script)
    expect(re.search(r"\bsmoothrt render\b", script), "the Indexed Job must run smoothrt render")
    claim, mount = claim_of(pod, container)
    expect(claim, "the render pods need a persistentVolumeClaim for the parts")

    spod = stitch["spec"]["template"]["spec"]
    (scontainer,) = spod["containers"]
    expect(re.search(r"\bsmoothrt stitch\b", shell_of(scontainer)), "the stitch Job runs stitch")
    sclaim, smount = claim_of(spod, scontainer)
    expect((sclaim, smount) == (claim, mount), "the stitch Job must mount the render Job's claim")
    expect(int(container_env(scontainer)["TILES"]) == tiles, "the stitch Job's TILES differs")
    waits = spod.get("initContainers", [])
    expect(len(waits) == 1 and claim_of(spod, waits[0]) == (claim, mount),
           "the stitch Job waits for the parts in an init container on the same claim")

    # --- dry run of the commands, the shared volume a temporary folder --------
    tmp = tempfile.mkdtemp(prefix="smoothrt_k8s_")
    try:
        data = os.path.join(tmp, "data")
        os.makedirs(data)
        scene = json.load(open(os.path.join(source, "scenes/cube_flat.json")))
        for obj in scene.get("objects", []):
            obj["mesh"] = os.path.join(source, "scenes", obj["mesh"])
        json.dump(scene, open(os.path.join(data, "scene.json"), "w"))
        bindir = os.path.join(tmp, "bin")
        os.makedirs(bindir)
        os.symlink(os.path.abspath(binary), os.path.join(bindir, "smoothrt"))

        def local(script):
            # The claim's mount path is the temporary folder; the image small.
            script = script.replace(mount, data)
            return re.sub(r"--width \d+ --height \d+", "--width 48 --height 27 --spp 1", script)

        def run(script, extra_env, timeout=120):
            environment = dict(os.environ, PATH=bindir + ":" + os.environ["PATH"], **extra_env)
            done = subprocess.run(["sh", "-c", local(script)], env=environment, timeout=timeout,
                                  capture_output=True, text=True)
            expect(done.returncode == 0, "%s failed (%d): %s" % (script, done.returncode,
                                                                  done.stderr))

        for index in range(tiles):  # Kubernetes sets JOB_COMPLETION_INDEX in each pod
            run(script, dict(env, JOB_COMPLETION_INDEX=str(index)))
        run(shell_of(waits[0]), container_env(waits[0]), timeout=30)
        run(shell_of(scontainer), container_env(scontainer))
        out = re.search(r"-o (\S+)\s*$", shell_of(scontainer)).group(1).replace(mount, data)
        whole = os.path.join(tmp, "whole.png")
        reference = re.sub(r'--tile "[^"]*"', "", script)
        reference = re.sub(r'-o "[^"]*"', "-o " + whole, reference)
        run(reference, {})
        expect(open(out, "rb").read() == open(whole, "rb").read(),
               "the stitched image differs from the one-process render")
    finally:
        shutil.rmtree(tmp)
    print("PASSED: %s: %d-index Indexed Job and stitch Job, dry-run stitched to the "
          "one-process bytes" % (path, tiles))


if __name__ == "__main__":
    main()
