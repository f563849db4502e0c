#!/usr/bin/env python3
"""Writes a 300,000-triangle Radiance scene (about 31 MB of text) for
bench/scene_parse_bench: a few materials, then triangles scattered in a 100 m
cube, written as xform would (one vertex per line).

  bench/make_big_scene.py OUT.rad [--triangles N]"""
import argparse
import random

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--triangles", type=int, default=300_000)
a = ap.parse_args()

rng = random.Random(3)
materials = ["white", "red", "green", "steel", "glass_pane"]
with open(a.out, "w") as f:
    f.write("# %d triangles for the scene parser benchmark\n" % a.triangles)
    f.write("void plastic white\n0\n0\n5 .7 .7 .7 0 0\n\n")
    f.write("void plastic red\n0\n0\n5 .6 .1 .1 .02 .05\n\n")
    f.write("void plastic green\n0\n0\n5 .1 .5 .1 0 0\n\n")
    f.write("void metal steel\n0\n0\n5 .6 .6 .62 .8 .1\n\n")
    f.write("void glass glass_pane\n0\n0\n3 .9 .9 .9\n\n")
    for i in range(a.triangles):
        x, y, z = (rng.uniform(0, 100) for _ in range(3))
        f.write("\n%s polygon t%d\n0\n0\n9\n" % (materials[i % len(materials)], i))
        for _ in range(3):
            f.write("\t%.4f %.4f %.4f\n" % (x + rng.uniform(0, 1), y + rng.uniform(0, 1), z + rng.uniform(0, 1)))
