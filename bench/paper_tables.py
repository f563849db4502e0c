#!/usr/bin/env python3
"""The paper's Tables 1 and 2 on our scenes.

For each shared scene at the paper's settings (3x3 cells per output pixel,
reduced with `pfilt -x /3 -y /3 -r .6`; cornell -ab 2, corridor and library
-ab 1; and cornell without irradiance cache, -aa 0 -ab 1 at 2x2 cells per
pixel), renders with tpict, apict and capict (whichever are built), plus a
second tpict with other random numbers (-u+), and capict with the thresholds of
TUNED where a case has them (a separate "capict tuned" column; the capict
column always runs the defaults), and writes:

  OUT/tables.md    Table 1: time and speedup over tpict;
                   Table 2: VDP % of each renderer against tpict, and tpict
                   against the second tpict (the noise floor)
  OUT/figures.json every figure
  OUT/NAME_RENDERER.hdr, OUT/NAME_RENDERER_vdp.png  pictures and VDP maps

  bench/paper_tables.py [--quick] [--size N] [--out DIR] [--scenes a,b] [--threads N] [--repeat N]

Times of the cached cases are the median of --repeat runs (default 3),
round-robin over the renderers; the case without a cache runs once.

--quick renders 64x64-pixel outputs (a CI smoke test: not timed seriously,
but the tables must come out with sane values). Nothing is faked: a renderer
that is not built gets no row.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# name, scene folder, options, cells per output pixel
CASES = [
    ("corridor", "corridor", ["-ab", "1"], 3),
    ("library", "library", ["-ab", "1"], 3),
    ("cornell", "cornell", ["-ab", "2"], 3),
    ("cornell_noic", "cornell", ["-aa", "0", "-ab", "1"], 2),
]
RENDERERS = ["tpict", "apict", "capict"]

# capict with thresholds tuned for a case, run as an extra, labelled column
# ("capict tuned"); the plain capict column always uses the defaults. Without
# the irradiance cache the indirect light is Monte Carlo noise of several per
# cent per cell, which the default thresholds refine everywhere: the tuned
# run makes the tests noise-aware (-pn 3) and relaxes the thresholds.
TUNED = {
    "cornell_noic": ["-pn", "3", "-pt", "1", "-pta", "1", "-ptg", "1", "-ptr", "1", "-psa", "16", "-psg", "4"],
}


def uses_cache(opts):
    """Whether a case's options leave rpict's irradiance cache on (-aa > 0)."""
    for i, o in enumerate(opts[:-1]):
        if o == "-aa":
            return float(opts[i + 1]) > 0
    return True


def run_render(binary, scene_dir, name, opts, cells, size, threads, out_path, extra=()):
    cmd = [binary, "-vf", name + ".vf", "-x", str(size * cells), "-y", str(size * cells),
           "-n", str(threads)] + list(opts) + list(extra) + [name + ".rad"]
    pfilt = [os.path.join(ROOT, "build", "pfilt", "pfilt"), "-x", "/%d" % cells, "-y", "/%d" % cells]
    if cells == 3:
        pfilt += ["-r", ".6"]
    else:
        pfilt.insert(1, "-1")
    start = time.monotonic()
    render = subprocess.Popen(cmd, cwd=scene_dir, stdout=subprocess.PIPE)
    with open(out_path, "wb") as out:
        filt = subprocess.run(pfilt, stdin=render.stdout, stdout=out)
    render.stdout.close()
    if render.wait() != 0 or filt.returncode != 0:
        raise SystemExit("paper_tables: failed: %s | %s" % (" ".join(cmd), " ".join(pfilt)))
    return time.monotonic() - start


def vdp(test, ref, png):
    pcompare = os.path.join(ROOT, "build", "pcompare", "pcompare")
    res = subprocess.run([pcompare, test, ref, "-png", png], capture_output=True, text=True)
    if res.returncode not in (0, 1):
        raise SystemExit("paper_tables: pcompare failed: " + res.stderr)
    m = re.search(r"vdp_visible=([0-9.]+)%", res.stdout)
    n = re.search(r"mean_ratio=([0-9.]+)", res.stdout)
    return float(m.group(1)), float(n.group(1))


def write_report(out_dir, md_name, json_name, lines, figures):
    """The markdown tables and the figures as JSON into out_dir; the tables to stdout."""
    with open(os.path.join(out_dir, md_name), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(out_dir, json_name), "w") as f:
        json.dump(figures, f, indent=1)
    print("\n".join(lines))


def parse_args(out_name):
    """The options both table scripts take, with --size and --repeat resolved
    (--quick: 64 pixels, one run) and the output folder made."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", out_name))
    ap.add_argument("--scenes", default=",".join(c[0] for c in CASES))
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--shared", default=os.path.join(ROOT, "..", "shared"))
    ap.add_argument("--size", type=int, default=0, help="output pixels across (default 512, --quick 64)")
    ap.add_argument("--repeat", type=int, default=0, help="runs per renderer of the cached cases (default 3, --quick 1)")
    a = ap.parse_args()
    a.size = a.size or (64 if a.quick else 512)
    a.repeat = a.repeat or (1 if a.quick else 3)
    a.wanted = set(a.scenes.split(","))
    os.makedirs(a.out, exist_ok=True)
    return a


def wanted_cases(a, program):
    """The cases --scenes names, each with its scene folder; exits 77 (a
    skipped test) when ../shared does not hold one."""
    for case, folder, opts, cells in CASES:
        if case not in a.wanted:
            continue
        scene_dir = os.path.join(a.shared, "scenes", folder)
        if not os.path.isdir(scene_dir):
            if os.environ.get("CI"):
                print("%s: no scene folder %s (CI is set: ../shared must be present)" % (program, scene_dir))
                sys.exit(1)
            print("%s: no scene folder %s: skipped" % (program, scene_dir))
            sys.exit(77)
        yield case, folder, opts, cells, scene_dir


def main():
    a = parse_args("paper")
    size = a.size
    built = [r for r in RENDERERS if os.access(os.path.join(ROOT, "build", "engine", "programs", r), os.X_OK)]
    if "tpict" not in built:
        raise SystemExit("paper_tables: build tpict first")
    figures = {"size": size, "threads": a.threads, "renderers": built, "scenes": {}}
    for case, folder, opts, cells, scene_dir in wanted_cases(a, "paper_tables"):
        entry = {"options": " ".join(opts), "cells_per_pixel": cells, "rows": {}}
        variants = built + ["tpict2"] + (["capict_tuned"] if "capict" in built and case in TUNED else [])
        # Times on a shared VM drift by +-20% between runs (the cache's fill,
        # and so the work, is the same every time unless -ao-): the cached cases run
        # every variant `--repeat` times, round-robin, and report the median.
        # The case without a cache does the same work every time and takes
        # minutes: once.
        rounds = max(1, a.repeat) if uses_cache(opts) else 1
        for k in range(rounds):
            for r in variants:
                binary = os.path.join(ROOT, "build", "engine", "programs",
                                      {"tpict2": "tpict", "capict_tuned": "capict"}.get(r, r))
                extra = {"tpict2": ["-u+"], "capict_tuned": TUNED.get(case, [])}.get(r, [])
                row = entry["rows"].setdefault(r, {"times_s": []})
                if extra:
                    row["options"] = " ".join(extra)
                pic = os.path.join(a.out, "%s_%s.hdr" % (case, r) if k == 0 else "%s_%s_again.hdr" % (case, r))
                t = run_render(binary, scene_dir, folder, opts, cells, size, a.threads, pic, extra)
                row["times_s"].append(round(t, 3))
                if k == 0:
                    row["picture"] = pic
                print("%-13s %-7s %7.2f s" % (case, r, t), flush=True)
        for row in entry["rows"].values():
            row["time_s"] = statistics.median(row["times_s"])
        ref = entry["rows"]["tpict"]["picture"]
        for r, row in entry["rows"].items():
            if r == "tpict":
                continue
            png = os.path.join(a.out, "%s_%s_vdp.png" % (case, r))
            row["vdp_percent"], row["mean_ratio"] = vdp(row["picture"], ref, png)
            if r != "tpict2":
                row["speedup"] = round(entry["rows"]["tpict"]["time_s"] / row["time_s"], 3)
        figures["scenes"][case] = entry

    tuned = "capict" in built and any("capict_tuned" in e["rows"] for e in figures["scenes"].values())
    cols = built + (["capict_tuned"] if tuned else [])
    label = {"capict_tuned": "capict tuned"}

    def cell(rows, r, key, fmt):
        return fmt % rows[r][key] if r in rows and key in rows[r] else "-"

    lines = ["# The paper's tables on our scenes (%dx%d output pixels, %d threads)" % (size, size, a.threads), "",
             "Table 1: render time (s, including pfilt; cached cases: median of %d runs) and speedup over tpict" % a.repeat,
             "",
             "| scene | " + " | ".join(label.get(r, r) for r in cols) + " | " +
             " | ".join("speedup " + label.get(r, r) for r in cols if r != "tpict") + " |",
             "|---" * (1 + len(cols) + len(cols) - 1) + "|"]
    for case, e in figures["scenes"].items():
        rows = e["rows"]
        lines.append("| %s | " % case + " | ".join(cell(rows, r, "time_s", "%.2f") for r in cols) + " | " +
                     " | ".join(cell(rows, r, "speedup", "%.2f") for r in cols if r != "tpict") + " |")
    lines += ["", "Table 2: VDP, % of pixels visibly different from tpict (tpict2: a second tpict, other random numbers: the noise floor)", "",
              "| scene | " + " | ".join(label.get(r, r) for r in cols if r != "tpict") + " | tpict2 |",
              "|---" * (len(cols) + 1) + "|"]
    for case, e in figures["scenes"].items():
        rows = e["rows"]
        lines.append("| %s | " % case + " | ".join(cell(rows, r, "vdp_percent", "%.2f") for r in cols if r != "tpict") +
                     " | %.2f |" % rows["tpict2"]["vdp_percent"])
    if tuned:
        lines += ["", "capict tuned: capict with " + "; ".join("%s `%s`" % (c, " ".join(o)) for c, o in TUNED.items()) +
                  " (other scenes: not run)."]
    write_report(a.out, "tables.md", "figures.json", lines, figures)

    # Sanity: every figure finite and in range; pictures not black.
    for case, e in figures["scenes"].items():
        for r, row in e["rows"].items():
            assert row["time_s"] > 0, (case, r)
            if "vdp_percent" in row:
                assert 0.0 <= row["vdp_percent"] <= 100.0, (case, r, row)
                assert 0.5 < row["mean_ratio"] < 2.0, ("mean luminance far from tpict's", case, r, row)


if __name__ == "__main__":
    main()
