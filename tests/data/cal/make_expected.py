#!/usr/bin/env python3
"""Writes inputs.txt and expected.txt of the function-language corpus by
running real Radiance (rcalc, oconv, rtrace on PATH, RAYPATH holding
Radiance's own lib/ with its rayinit.cal). See README.md.

Usage: make_expected.py [--inputs]   (--inputs also rewrites inputs.txt)
"""
import os
import random
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
PRELUDE = "x=$1;y=$2;t=$3;p=$4"
# The ray variables and arg() that rayinit.cal's names need, from the inputs
# (real rcalc has none of them).
RAY_PRELUDE = ("arg(n)=select(n+1,10,x,y,t,p,x*2,y*2,t*2,p*2,x+y,x-y);"
               "Dx=x/3;Dy=y/3;Dz=t-.5;Nx=t-.5;Ny=.3;Nz=sqrt(1-Nx*Nx-Ny*Ny);"
               "Px=x;Py=y;Pz=p;NxP=Nx;NyP=Ny;NzP=Nz;RdotP=-(Dx*Nx+Dy*Ny+Dz*Nz)")
ROWS = 40


def make_inputs():
    rng = random.Random(14)
    rows = [(0.0, 0.0, 0.0, 1.0), (-2.0, 2.0, 0.5, 2.0), (2.5, -1.5, 0.25, 0.5), (1.0, -1.0, 0.999, 10.0)]
    while len(rows) < ROWS:
        rows.append((rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0, 1), rng.uniform(0.5, 10)))
    with open(os.path.join(HERE, "inputs.txt"), "w") as f:
        for r in rows:
            f.write(" ".join("%.17g" % v for v in r) + "\n")


def read_cases():
    cases = []
    with open(os.path.join(HERE, "expressions.txt")) as f:
        for line in f:
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            kind, text = line.split("\t", 1)
            cases.append((kind, text))
    return cases


def doubles(data):
    return list(struct.unpack("<%dd" % (len(data) // 8), data))


def run_rcalc(kind, text, inputs):
    args = ["rcalc", "-od", "-w", "-e", PRELUDE]
    if kind == "rayinit":
        args += ["-f", "rayinit.cal", "-e", RAY_PRELUDE]
    args += ["-e", text]
    return doubles(subprocess.run(args, input=inputs.encode(), capture_output=True, check=True).stdout)


def run_rtrace(text, rows, tmp):
    # Each row is a ray hitting the plane z = 0 at Px = its index; the
    # function file picks that row's inputs. The value goes out in three
    # float channels exact to 2^-68 (rtrace's colours are floats): the
    # value to 2^-20, the next 24 bits, and the rest.
    cal = os.path.join(tmp, "corpus.cal")
    with open(cal, "w") as f:
        for i, name in enumerate("xytp"):
            f.write("%s = select(floor(Px+.5)+1,%s);\n" % (name, ",".join("%.17g" % r[i] for r in rows)))
        f.write("hi(v) = floor(v*1048576)/1048576;\n")
        f.write("rest(v) = v*1048576 - floor(v*1048576);\n")
        f.write("mid(v) = floor(rest(v)*16777216)/16777216;\n")
        f.write("lo(v) = rest(v)*16777216 - floor(rest(v)*16777216);\n")
    scene = os.path.join(tmp, "corpus.rad")
    with open(scene, "w") as f:
        f.write("void colorfunc cf\n4 hi(%s) mid(%s) lo(%s) corpus.cal\n0\n0\n" % (text, text, text))
        f.write("cf glow g\n0\n0\n4 1 1 1 0\n")
        f.write("g polygon p\n0\n0\n12 -1 -1 0  1000 -1 0  1000 1 0  -1 1 0\n")
    octree = subprocess.run(["oconv", scene], capture_output=True, check=True, cwd=tmp).stdout
    with open(os.path.join(tmp, "corpus.oct"), "wb") as f:
        f.write(octree)
    rays = "".join("%d 0 1 0 0 -1\n" % i for i in range(len(rows)))
    out = subprocess.run(["rtrace", "-h", "-ov", "-ab", "0", "-fad", "corpus.oct"], input=rays.encode(),
                         capture_output=True, check=True, cwd=tmp).stdout
    v = doubles(out)
    return [v[i] + (v[i + 1] + v[i + 2] / 16777216) / 1048576 for i in range(0, len(v), 3)]


def main():
    if "--inputs" in sys.argv:
        make_inputs()
    with open(os.path.join(HERE, "inputs.txt")) as f:
        inputs = f.read()
    rows = [tuple(float(v) for v in line.split()) for line in inputs.splitlines()]
    lines = []
    with tempfile.TemporaryDirectory() as tmp:
        for kind, text in read_cases():
            values = run_rtrace(text, rows, tmp) if kind == "rtrace" else run_rcalc(kind, text, inputs)
            lines.append(" ".join("%.17g" % v for v in values))
    with open(os.path.join(HERE, "expected.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
