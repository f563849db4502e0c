#!/usr/bin/env python3
"""Sampling error of apict and capict against tpict, with the irradiance
cache taken out of the comparison.

Two renders with a cache differ mostly by the cache (its records depend on
the order in which pixels ask for them: two tpict runs differ visibly on
15-80% of the pixels, Table 2 of paper_tables.py), which hides how much
error the adaptive samplers add. Here every renderer starts from a copy of
one cache file made by a first tpict run (-af), so only sampling differs;
the case without a cache (cornell -aa 0) is compared directly. (The
copies are not frozen: a renderer may still add records where the first run
made none, in its own order; in our runs the record counts stayed equal
within a few.) The scenes,
options and reductions are paper_tables.py's; the picture each renderer is
compared with is the seeded tpict's.

  bench/sampling_error.py [--quick] [--size N] [--out DIR] [--scenes a,b] [--threads N] [--repeat N]

Writes OUT/sampling_error.md (relative RMSE, VDP, times and speedups over
tpict per renderer; cached cases timed as the median of --repeat runs) and
OUT/sampling_error.json. --quick renders 64x64-pixel outputs (a smoke test).
"""
import os
import re
import shutil
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import paper_tables as pt  # noqa: E402  (the cases, the render and pfilt pipeline)

ROOT = pt.ROOT
RENDERERS = ["tpict", "apict", "capict"]


def compare(test, ref):
    pcompare = os.path.join(ROOT, "build", "pcompare", "pcompare")
    res = subprocess.run([pcompare, test, ref], capture_output=True, text=True)
    if res.returncode not in (0, 1):
        raise SystemExit("sampling_error: pcompare failed: " + res.stderr)
    rmse = float(re.search(r"rel_rmse=([0-9.eE+-]+)", res.stdout).group(1))
    vdp = float(re.search(r"vdp_visible=([0-9.]+)%", res.stdout).group(1))
    return rmse, vdp


def main():
    a = pt.parse_args("sampling_error")
    size = a.size
    binaries = {r: os.path.join(ROOT, "build", "engine", "programs", r) for r in RENDERERS}
    for r, b in binaries.items():
        if not os.access(b, os.X_OK):
            raise SystemExit("sampling_error: build %s first" % r)

    figures = {"size": size, "threads": a.threads, "scenes": {}}
    for case, folder, opts, cells, scene_dir in pt.wanted_cases(a, "sampling_error"):
        cached = pt.uses_cache(opts)
        fill = os.path.join(a.out, case + "_fill.amb")
        if cached:
            if os.path.exists(fill):
                os.remove(fill)
            pt.run_render(binaries["tpict"], scene_dir, folder, opts, cells, size, a.threads,
                          os.path.join(a.out, case + "_fill.hdr"), ["-af", fill])
        rows = {}
        # As paper_tables: --repeat rounds, round-robin, median time (the
        # case without a cache once); pictures from the first round.
        rounds = max(1, a.repeat) if cached else 1
        for k in range(rounds):
            for r in RENDERERS:
                extra = []
                if cached:
                    own = os.path.join(a.out, "%s_%s.amb" % (case, r))
                    shutil.copyfile(fill, own)
                    extra = ["-af", own]
                pic = os.path.join(a.out, "%s_%s%s.hdr" % (case, r, "" if k == 0 else "_again"))
                t = pt.run_render(binaries[r], scene_dir, folder, opts, cells, size, a.threads, pic, extra)
                row = rows.setdefault(r, {"picture": pic, "times_s": []})
                row["times_s"].append(round(t, 3))
                print("%-13s %-7s %7.2f s" % (case, r, t), flush=True)
        for row in rows.values():
            row["time_s"] = statistics.median(row["times_s"])
        for r in ("apict", "capict"):
            rows[r]["rel_rmse"], rows[r]["vdp_percent"] = compare(rows[r]["picture"], rows["tpict"]["picture"])
            rows[r]["speedup"] = round(rows["tpict"]["time_s"] / rows[r]["time_s"], 3)
        figures["scenes"][case] = {"options": " ".join(opts), "shared_cache": cached, "rows": rows}

    lines = ["# Sampling error against tpict (%dx%d output pixels, %d threads)" % (size, size, a.threads), "",
             "Every renderer starts from a copy of one irradiance cache (cornell_noic: no cache), so only",
             "sampling differs. Relative RMSE of luminance and VDP (% of pixels visibly different).", "",
             "Times (s, including pfilt; cached cases: median of %d runs) with the cache already filled," % a.repeat,
             "so the speedups over tpict are the samplers' own.", "",
             "| scene | apict rel RMSE | capict rel RMSE | apict VDP % | capict VDP % | tpict s | apict s | capict s |"
             " speedup apict | speedup capict |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for case, e in figures["scenes"].items():
        rw = e["rows"]
        lines.append("| %s | %.4f | %.4f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |" % (
            case, rw["apict"]["rel_rmse"], rw["capict"]["rel_rmse"], rw["apict"]["vdp_percent"],
            rw["capict"]["vdp_percent"], rw["tpict"]["time_s"], rw["apict"]["time_s"], rw["capict"]["time_s"],
            rw["apict"]["speedup"], rw["capict"]["speedup"]))
    pt.write_report(a.out, "sampling_error.md", "sampling_error.json", lines, figures)

    # Sanity: with only sampling differing, the errors are small.
    for case, e in figures["scenes"].items():
        for r in ("apict", "capict"):
            row = e["rows"][r]
            assert 0.0 <= row["vdp_percent"] <= 100.0, (case, r, row)
            assert 0.0 <= row["rel_rmse"] < 0.5, ("sampling error implausibly large", case, r, row)
            assert row["speedup"] > 0, (case, r, row)


if __name__ == "__main__":
    main()
