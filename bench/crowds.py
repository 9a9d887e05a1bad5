#!/usr/bin/env python3
"""The crowd tables of bench/README.md: `sinew bench` at 1 / 100 / 1,024 / 8,192 characters, 1 and
2 threads, forward and random, for the Fox, the PAB biped and RobotExpressive, in two builds (v3
and v1), with ozz-animation 0.16 (shared/anchors/ozz) side by side where its harness has the model.

With --keys raw,reduced,compressed each model is first converted to .sinew files (`sinew convert
MODEL OUT.sinew --keys K --unit U`, in a temporary directory) and every sinew row is run on each,
labelled by its keys (compressed: `sinew bench --compressed`, the kind-7 clips sampled); without
--keys, sinew samples the model file itself with every key (`sinew bench --keys raw`).

Every round runs every program once per configuration, the order rotating from round to round, so
a slow spell of the shared machine hits all of them alike. Prints markdown; --raw FILE keeps every
JSON line. Wall-clock medians (minima) of ns per character-frame; `cpu` is the CPU time of all
threads per character-frame (bench --json's cpu_ns_per_character_frame), median.

  bench/crowds.py --v3 build/dev/apps/sinew/sinew --v1 build/v1/apps/sinew/sinew \
      [--ozz /work/ozz-build] [--rounds 5] [--ks 1,100,1024,8192] [--keys raw,reduced,compressed] [--raw out.jsonl]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

MODELS = [  # name, file, clips, ozz data dir (None: not in ozz's harness), ozz glTF, budget, unit (m)
    ("Fox", "assets/Fox/Fox.glb", "Walk,Run", "fox", "assets/Fox/Fox.glb", 4e5, 1.0),
    ("PAB biped", "assets/PabLocomotion/locomotions.fbx", "walk,run", None, None, 1.2e5, 0.01),
    ("RobotExpressive", "assets/RobotExpressive/RobotExpressive.glb", "Walking,Running", "extra",
     "robot-walkrun.glb", 2.5e5, 1.0),
]
KEYS = ("raw", "reduced", "compressed")


def frames_for(k, budget, random):
    n = int(budget / k)
    if random:
        n //= 2
    return max(n, 3)


def run(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def instructions(cmd):
    """Ir per character-frame: (Ir(3000 frames) - Ir(1000 frames)) / 2000, K = 1."""
    ir = []
    for frames in (1000, 3000):
        p = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null"] + cmd +
                           ["--frames", str(frames), "--characters", "1"], capture_output=True, text=True, check=True)
        line = [l for l in p.stderr.splitlines() if "Collected" in l][-1]
        ir.append(int(line.split()[-1]))
    return (ir[1] - ir[0]) / 2000


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--v3", required=True)
    ap.add_argument("--v1")
    ap.add_argument("--ozz", default="/work/ozz-build")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--ks", default="1,100,1024,8192")
    ap.add_argument("--models", default="Fox,PAB biped,RobotExpressive")
    ap.add_argument("--keys", help="comma-separated raw,reduced,compressed: convert each model first and "
                    "run the sinew rows on each .sinew file (default: the model file as it is)")
    ap.add_argument("--raw")
    ap.add_argument("--callgrind-only", action="store_true", help="only the instruction table")
    args = ap.parse_args()
    ks = [int(k) for k in args.ks.split(",")]
    wanted = args.models.split(",")
    builds = [("v3", args.v3)] + ([("v1", args.v1)] if args.v1 else [])
    keys = args.keys.split(",") if args.keys else [None]
    for k in keys:
        if k is not None and k not in KEYS:
            ap.error(f"--keys: '{k}' is not one of {', '.join(KEYS)}")
    raw = open(args.raw, "w") if args.raw else None
    results = {}  # (model, program, k, threads, mode) -> [json]
    models = [m for m in MODELS if m[0] in wanted]
    tmp = tempfile.TemporaryDirectory(prefix="sinew-crowds-")
    files = {}  # (model, keys) -> the file sinew benches
    for model in models:
        for kind in keys:
            if kind is None:
                files[(model[0], kind)] = model[1]
                continue
            out = os.path.join(tmp.name, f"{model[0].replace(' ', '-')}-{kind}.sinew")
            c = subprocess.run([args.v3, "convert", model[1], out, "--keys", kind, "--unit", str(model[6])],
                               capture_output=True, text=True)
            if c.returncode != 0:
                sys.exit(f"{model[0]}: sinew convert --keys {kind} failed: {c.stderr.strip()}")
            # A clip the compressor kept raw has no kind-7 twin: bench --compressed refuses the file.
            probe = [args.v3, "bench", out, "--clips", model[2], "--frames", "1", "--json"]
            p = subprocess.run(probe + (["--compressed"] if kind == "compressed" else []), capture_output=True, text=True)
            if p.returncode != 0:
                print(f"{model[0]}, keys {kind}: skipped: {p.stderr.strip()}", file=sys.stderr)
                continue
            files[(model[0], kind)] = out

    def sinew_programs(model):
        """(label, build, keys kind) of every sinew row of `model`."""
        for build, _ in builds:
            for kind in keys:
                if (model[0], kind) in files:
                    yield (f"sinew {build}" + (f" {kind}" if kind else ""), build, kind)

    def programs(model):
        name, path, clips, ozz_dir, ozz_gltf, _, _ = model
        binaries = dict(builds)
        for label, build, kind in sinew_programs(model):
            for threads in (1, 2):
                for mode in ("forward", "random"):
                    cmd = [binaries[build], "bench", files[(name, kind)], "--clips", clips, "--threads", str(threads), "--json"]
                    if kind == "compressed":
                        cmd.append("--compressed")
                    if kind is None:
                        cmd += ["--keys", "raw"]
                    if mode == "random":
                        cmd.append("--random")
                    yield (label, threads, mode, cmd)
        if ozz_dir is None:
            return
        data = os.path.join(args.ozz, "data", ozz_dir)
        a, b = clips.split(",") if ozz_dir == "fox" else ("walk", "run")
        gltf = ozz_gltf if ozz_dir == "fox" else os.path.join(args.ozz, ozz_gltf)
        for variant in ("sse2", "avx2"):
            binary = os.path.join(args.ozz, "bin", f"ozz_frame_bench_{variant}")
            if not os.access(binary, os.X_OK):
                continue
            base = [binary, "--skeleton", f"{data}/skeleton.ozz", "--anim-a", f"{data}/{a}.ozz",
                    "--anim-b", f"{data}/{b}.ozz", "--gltf", gltf]
            yield (f"ozz {variant}", 1, "forward", base)
            yield (f"ozz {variant}", 1, "random", base + ["--random", "--no-reset"])  # context kept
            yield (f"ozz {variant} reset", 1, "random", base + ["--random"])  # context reset

    if args.callgrind_only:
        print("| model | program | forward Ir / character-frame | random Ir / character-frame |")
        print("|---|---|---|---|")
        for model in models:
            cmds = {}
            for prog, threads, mode, cmd in programs(model):
                if threads == 1 and not prog.endswith("reset"):
                    cmds.setdefault(prog, {})[mode] = cmd
            for prog, c in cmds.items():
                f = instructions(c["forward"])
                r = instructions(c["random"])
                print(f"| {model[0]} | {prog} | {f:,.0f} | {r:,.0f} |", flush=True)
        return
    for r in range(args.rounds):
        for model in models:
            progs = list(programs(model))
            for k in ks:
                for i in range(len(progs)):
                    prog, threads, mode, cmd = progs[(i + r) % len(progs)]
                    frames = frames_for(k, model[5], mode == "random")
                    j = run(cmd + ["--frames", str(frames), "--characters", str(k)])
                    j.update(model=model[0], program=prog, k=k, requested_threads=threads, round=r)
                    results.setdefault((model[0], prog, k, threads, mode), []).append(j)
                    if raw:
                        raw.write(json.dumps(j) + "\n")
                        raw.flush()
        print(f"round {r + 1}/{args.rounds} done", file=sys.stderr)

    for model in models:
        progs = []
        for prog, threads, mode, _ in programs(model):
            if (prog, threads) not in progs:
                progs.append((prog, threads))
        for mode in ("forward", "random"):
            print(f"\n{model[0]} ({model[2]}), {mode}: ns per character-frame, median (min) of {args.rounds}; cpu median\n")
            head = "| K |" + "".join(f" {p}, {t} thr |" for p, t in progs)
            print(head)
            print("|---|" + "---|" * len(progs))
            for k in ks:
                row = f"| {k:,} |"
                for p, t in progs:
                    v = results.get((model[0], p, k, t, mode))
                    if not v:
                        row += " |"
                        continue
                    wall = [x["ns_per_character_frame"] for x in v]
                    cell = f" {statistics.median(wall):,.0f} ({min(wall):,.0f})"
                    cpu = [x["cpu_ns_per_character_frame"] for x in v if "cpu_ns_per_character_frame" in x]
                    if cpu:
                        cell += f"; cpu {statistics.median(cpu):,.0f}"
                    row += cell + " |"
                print(row)
        for label, _, _ in sinew_programs(model):
            print(f"\n{model[0]}, {label}: 2 threads / 1 thread, wall-clock median speedup; "
                  "and 2 x cpu(1) / cpu(2), the speedup two free cores would give\n")
            print("| K | forward wall | forward cpu-based | random wall | random cpu-based |")
            print("|---|---|---|---|---|")
            for k in ks:
                if k == 1:
                    continue  # one character runs on the calling thread at any thread count
                cells = []
                for mode in ("forward", "random"):
                    one = results.get((model[0], label, k, 1, mode))
                    two = results.get((model[0], label, k, 2, mode))
                    if not one or not two:
                        cells += ["", ""]
                        continue
                    w1 = statistics.median(x["ns_per_character_frame"] for x in one)
                    w2 = statistics.median(x["ns_per_character_frame"] for x in two)
                    c1 = statistics.median(x["cpu_ns_per_character_frame"] for x in one)
                    c2 = statistics.median(x["cpu_ns_per_character_frame"] for x in two)
                    cells += [f"{w1 / w2:.2f}", f"{2 * c1 / c2:.2f}"]
                print(f"| {k:,} | " + " | ".join(cells) + " |")
    state = {}
    for (m, p, k, t, mode), v in results.items():
        if p.startswith("sinew") and "state_bytes_per_character" in v[0]:
            state[(m, v[0].get("clips", "raw"), p.split(" ", 2)[2] if p.count(" ") >= 2 else "")] = (
                v[0]["state_bytes_per_character"], v[0]["scratch_bytes_per_thread"])
    print("\n| model | keys | clips sampled | state bytes per character | scratch bytes per thread |\n|---|---|---|---|---|")
    for (m, clips, kind), (s, sc) in state.items():
        print(f"| {m} | {kind or 'file'} | {clips} | {s:,} | {sc:,} |")


if __name__ == "__main__":
    main()
