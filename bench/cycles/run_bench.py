#!/usr/bin/python3
"""The Lucent / Cycles peer benchmark; run through run_bench.sh (see README.md)."""
import argparse
import json
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import compare  # noqa: E402

# Cameras and lights both renderers get (the shared scenes have no camera; FlightHelmet has no
# light, and Lucent's stand-in sun is not in the file, so an explicit one is added).
SCENES = {
    "cornell-box": {
        "file": "cornell-box/CornellBox.glb",
        # The classic Cornell box camera, mirrored to this file's -x, -z placement.
        "prepare": ["--eye=-278,273,800", "--target=-278,273,0", "--yfov=0.6858", "--znear=1"],
        "environment": 0.0,
        "emitters_above": 20.0,  # the ceiling light (radiance 100) seen directly
    },
    "flight-helmet": {
        "file": "flight-helmet/FlightHelmet.gltf",
        "prepare": ["--eye=0.44,0.70,1.06", "--target=-0.02,0.36,0.014", "--yfov=0.7", "--znear=0.01",
                    "--sun=-0.35,-1,-0.45,3"],
        "environment": 0.2,
        "emitters_above": None,
    },
}


class Bench:
    def __init__(self, a):
        self.a = a
        self.log = open(os.path.join(a.work, "log.txt"), "a")

    def run(self, cmd):
        self.log.write("$ " + " ".join(cmd) + "\n")
        self.log.flush()
        t0 = time.perf_counter()
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        wall = time.perf_counter() - t0
        self.log.write(p.stdout)
        if p.returncode != 0:
            raise SystemExit(f"failed ({p.returncode}): {' '.join(cmd)}\n{p.stdout[-3000:]}")
        return p.stdout, wall

    def cycles(self, scene, out, spp, seed, time_limit=0.0, diffuse=False):
        cmd = [self.a.blender, "-b", "--factory-startup", "-P", os.path.join(HERE, "render_cycles.py"), "--",
               scene["path"], "--spp", str(spp), "--width", str(self.a.width), "--height", str(self.a.height),
               "--bounces", str(self.a.bounces), "--seed", str(seed), "--out", out,
               "--camera-from", scene["camera"], "--environment", str(scene["environment"]),
               "--threads", str(self.a.threads), "--time-limit", str(time_limit)]
        if diffuse:
            cmd.append("--diffuse")
        text, _ = self.run(cmd)
        m = re.search(r"CYCLES_RESULT (\{.*\})", text)
        return {"seconds": json.loads(m.group(1))["render_seconds"], "spp": None if time_limit else spp}

    def lucent(self, scene, out, spp, seed, time_limit=0.0):
        cmd = [self.a.lucent, "render", scene["path"], "--method", "pt", "--width", str(self.a.width),
               "--height", str(self.a.height), "--max-bounces", str(self.a.bounces), "--seed", str(seed),
               "--environment", str(scene["environment"]), "-o", out]
        cmd += ["--time-limit", str(time_limit)] if time_limit else ["--spp", str(spp)]
        text, _ = self.run(cmd)
        m = re.search(r"path traced (\d+) spp in ([0-9.]+) s \(BVH ([0-9.]+) s\)", text)
        # render() in Cycles includes its scene sync (BVH build, textures); Lucent's tracing
        # time leaves the BVH build out, so it is given alongside.
        return {"seconds": float(m.group(2)), "spp": int(m.group(1)), "bvh_seconds": float(m.group(3))}

    def prepare(self, name, diffuse=False):
        spec = SCENES[name]
        d = os.path.join(self.a.work, name + ("-diffuse" if diffuse else ""))
        cmd = [sys.executable, os.path.join(HERE, "prepare_scene.py"), os.path.join(self.a.scenes, spec["file"]), d]
        cmd += spec["prepare"] + (["--diffuse"] if diffuse else [])
        text, _ = self.run(cmd)
        return {"path": text.strip().splitlines()[-1], "camera": os.path.join(d, "camera.json"),
                "environment": spec["environment"], "emitters_above": spec["emitters_above"]}

    def reference(self, scene, renderer, tag, diffuse=False):
        """Average of renders with seeds the measured images do not use."""
        parts = []
        for k in range(self.a.ref_seeds):
            out = os.path.join(self.a.work, f"{tag}-{renderer}-ref{k}.exr")
            seed = 1000 + k
            if renderer == "cycles":
                self.cycles(scene, out, self.a.ref_spp, seed, diffuse=diffuse)
            else:
                self.lucent(scene, out, self.a.ref_spp, seed)
            parts.append(out)
        ref = os.path.join(self.a.work, f"{tag}-{renderer}-ref.exr")
        compare.main(["average", ref] + parts)
        return ref


def diff(image, ref, scene):
    d = compare.diff(image, ref, True)
    out = {k: d[k] for k in ("rmse", "relmse", "relmse_trimmed", "mean_ratio", "mean_abs_rel", "nonfinite_or_negative")}
    if scene["emitters_above"] is not None:
        m = compare.diff(image, ref, True, scene["emitters_above"])
        out["no_emitters"] = {k: m[k] for k in ("pixels", "relmse", "mean_ratio", "mean_abs_rel")}
    return out


def ratio_text(d):
    m = d.get("no_emitters", d)
    return ("mean ratio R,G,B = " + ", ".join(f"{v:.3f}" for v in m["mean_ratio"]) +
            f", mean |diff| / mean = {m['mean_abs_rel']:.3f}" + (" (visible light masked)" if "no_emitters" in d else ""))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--lucent", required=True)
    p.add_argument("--blender", default="blender")
    p.add_argument("--scenes", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--json", required=True)
    p.add_argument("--only", nargs="*", default=list(SCENES))
    p.add_argument("--width", type=int, default=192)
    p.add_argument("--height", type=int, default=192)
    p.add_argument("--bounces", type=int, default=8)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--spp", type=int, nargs="*", default=[16, 64, 256])
    p.add_argument("--seconds", type=float, nargs="*", default=[2.0, 6.0, 18.0])
    p.add_argument("--ref-spp", type=int, default=512)
    p.add_argument("--ref-seeds", type=int, default=2)
    a = p.parse_args()
    os.makedirs(a.work, exist_ok=True)
    b = Bench(a)
    report = {"settings": {k: v for k, v in vars(a).items() if k not in ("work", "json")}, "scenes": {}}

    for name in a.only:
        print(f"== {name}", flush=True)
        scene = b.prepare(name)
        res = {"equal_spp": [], "equal_time": []}
        # Cycles' fixed cost inside render() (scene sync, BVH, textures), from a 1-sample render.
        res["cycles_1spp_seconds"] = b.cycles(scene, os.path.join(a.work, f"{name}-cycles-1spp.exr"), 1, 0)["seconds"]
        refs = {r: b.reference(scene, r, name) for r in ("cycles", "lucent")}
        # Same scene? Lucent's converged image against Cycles' (each reference's own noise is
        # far below the differences this is meant to show).
        res["lucent_ref_vs_cycles_ref"] = diff(refs["lucent"], refs["cycles"], scene)
        if name == "cornell-box":
            # Like for like: pure Lambert on both sides (Cycles' Principled diffuse is not).
            dscene = b.prepare(name, diffuse=True)
            dl = os.path.join(a.work, f"{name}-diffuse-lucent.exr")
            dc = os.path.join(a.work, f"{name}-diffuse-cycles.exr")
            b.lucent(dscene, dl, a.ref_spp, 2000)
            b.cycles(dscene, dc, a.ref_spp, 2000, diffuse=True)
            res["diffuse_lucent_vs_cycles"] = diff(dl, dc, dscene)
        for spp in a.spp:
            for r in ("cycles", "lucent"):
                out = os.path.join(a.work, f"{name}-{r}-{spp}spp.exr")
                t = (b.cycles if r == "cycles" else b.lucent)(scene, out, spp, 0)
                row = {"renderer": r, "spp": spp, "seconds": t["seconds"], "bvh_seconds": t.get("bvh_seconds"),
                       "vs_own_ref": diff(out, refs[r], scene), "vs_cycles_ref": diff(out, refs["cycles"], scene)}
                res["equal_spp"].append(row)
                print(f"  {r:6s} {spp:4d} spp  {t['seconds']:7.2f} s  relMSE own ref {row['vs_own_ref']['relmse']:.4g}", flush=True)
        for s in a.seconds:
            for r in ("cycles", "lucent"):
                out = os.path.join(a.work, f"{name}-{r}-{s:g}s.exr")
                if r == "cycles":
                    t = b.cycles(scene, out, 1 << 20, 0, time_limit=s)
                    # Cycles' time limit leaves its sync out and ends after the sample it is in:
                    # it traces past the budget (18.8 s of 18 on FlightHelmet). Lucent gets the
                    # time Cycles traced, so the two are compared at equal time.
                    traced = max(t["seconds"] - res["cycles_1spp_seconds"], 0.1)
                else:
                    t = b.lucent(scene, out, 0, 0, time_limit=traced)
                row = {"renderer": r, "budget": s, "seconds": t["seconds"], "spp": t["spp"],
                       "vs_own_ref": diff(out, refs[r], scene), "vs_cycles_ref": diff(out, refs["cycles"], scene)}
                res["equal_time"].append(row)
                print(f"  {r:6s} {s:5g} s budget  {t['seconds']:7.2f} s  relMSE own ref {row['vs_own_ref']['relmse']:.4g}", flush=True)
        report["scenes"][name] = res
        json.dump(report, open(a.json, "w"), indent=1)

    print_tables(report)
    json.dump(report, open(a.json, "w"), indent=1)


def print_tables(report):
    s = report["settings"]
    print(f"\n{s['width']}x{s['height']}, max bounces {s['bounces']}, {s['threads']} threads; "
          f"references: {s['ref_seeds']} seeds x {s['ref_spp']} spp per renderer")
    for name, res in report["scenes"].items():
        print(f"\n### {name}")
        m = res["lucent_ref_vs_cycles_ref"]
        print("Lucent reference / Cycles reference: " + ratio_text(m))
        if "diffuse_lucent_vs_cycles" in res:
            m = res["diffuse_lucent_vs_cycles"]
            print("Pure-diffuse variant, Lucent / Cycles: " + ratio_text(m))
        print(f"Cycles render() at 1 spp (its sync, BVH and texture cost): {res['cycles_1spp_seconds']:.2f} s")
        print("\n| spp | Cycles render() s | Lucent trace s + BVH s | Cycles/Lucent time | Cycles relMSE | Lucent relMSE |")
        print("|---:|---:|---:|---:|---:|---:|")
        by = {(r["renderer"], r["spp"]): r for r in res["equal_spp"]}
        for spp in s["spp"]:
            c, l = by[("cycles", spp)], by[("lucent", spp)]
            lt = l["seconds"] + l["bvh_seconds"]
            print(f"| {spp} | {c['seconds']:.2f} | {l['seconds']:.2f} + {l['bvh_seconds']:.2f} | {c['seconds'] / max(lt, 1e-9):.2f} | "
                  f"{c['vs_own_ref']['relmse']:.4g} | {l['vs_own_ref']['relmse']:.4g} |")
        print("\n| budget s | Cycles render() s | Lucent trace s (spp) | Cycles relMSE | Lucent relMSE | Lucent/Cycles relMSE "
              "| the same, worst 0.1% of pixels left out | Lucent relMSE vs Cycles ref |")
        print("|---:|---:|---:|---:|---:|---:|---:|---:|")
        by = {(r["renderer"], r["budget"]): r for r in res["equal_time"]}
        for t in s["seconds"]:
            c, l = by[("cycles", t)], by[("lucent", t)]
            cr, lr = c["vs_own_ref"], l["vs_own_ref"]
            trimmed = (f"{lr['relmse_trimmed'] / max(cr['relmse_trimmed'], 1e-30):.2f}"
                       if "relmse_trimmed" in lr and "relmse_trimmed" in cr else "-")
            print(f"| {t:g} | {c['seconds']:.2f} | {l['seconds']:.2f} ({l['spp']}) | {cr['relmse']:.4g} | "
                  f"{lr['relmse']:.4g} | {lr['relmse'] / max(cr['relmse'], 1e-30):.2f} | {trimmed} | "
                  f"{l['vs_cycles_ref']['relmse']:.4g} |")


if __name__ == "__main__":
    main()
