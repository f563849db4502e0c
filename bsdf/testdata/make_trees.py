#!/usr/bin/env python3
"""Writes the small tensor-tree BSDF files the tests use (our own data, from
closed forms; not genBSDF's): run from this folder, `python3 make_trees.py`.
Each value is the BSDF at its cell's centre.

lambert_tt3.xml  TensorTree3, Lambertian reflection of 0.5 on both sides
                 (all of it is the Lambertian part: it must equal plastic's
                 closed form); a root branch, the unused upper half of the
                 incident coordinate single zero values.
frosted_tt3.xml  TensorTree3, a frosted pane: a Gaussian lobe around the
                 straight-through direction (sigma .25 in the projected disk,
                 60%) on a diffuse 8%, a mirror lobe (sigma .12, 6%) on a
                 diffuse 4% on both sides; 16 cells along each coordinate.
aniso_tt4.xml    TensorTree4, an anisotropic (lenticular) panel: transmitted
                 and reflected lobes elongated along x (sigma .35 by .12),
                 40% and 8%, on diffuse 6% and 5%; 8 cells along each
                 coordinate, a root branch of 16 grids.
"""
import math


def square_to_disk(sx, sy):
    """Shirley and Chiu's concentric map, Radiance's conventions."""
    a, b = 2 * sx - 1, 2 * sy - 1
    if a > -b:
        if a > b:
            r, phi = a, (math.pi / 4) * (b / a)
        else:
            r, phi = b, (math.pi / 4) * (2 - a / b)
    elif a < b:
        r, phi = -a, (math.pi / 4) * (4 + b / a)
    else:
        r = -b
        phi = (math.pi / 4) * (6 - a / b) if b != 0 else 0.0
    return r * math.cos(phi), r * math.sin(phi)


def lobe(ix, iy, ox, oy, weight, sx, sy):
    """A Gaussian lobe in the projected disk around -incident (the mirror and
    the straight-through direction), `weight` of the light (roughly)."""
    dx, dy = ox + ix, oy + iy
    return weight / (2 * math.pi * sx * sy) * math.exp(-0.5 * ((dx / sx) ** 2 + (dy / sy) ** 2))


def grid(nd, lg, corner, size, f):
    """A leaf grid of 2^(nd lg) values over the cube at `corner` (dimension 0
    the slowest), f(centre) at each cell."""
    n = 1 << lg
    cell = size / n
    vals = []
    for k in range(n ** nd):
        idx = [(k // n ** (nd - 1 - i)) % n for i in range(nd)]
        vals.append(f([corner[i] + (idx[i] + 0.5) * cell for i in range(nd)]))
    return "{ " + " ".join("%.7g" % v for v in vals) + " }"


def branch(nd, lg, f, skip=None):
    """A root branch of 2^nd grids (child bit i: upper half of dimension i);
    skip(child) gives a single value for children that need no grid."""
    parts = []
    for k in range(1 << nd):
        corner = [0.5 * ((k >> i) & 1) for i in range(nd)]
        if skip and skip(k):
            parts.append("{ %s }" % skip(k))
        else:
            parts.append(grid(nd, lg, corner, 0.5, f))
    return "{\n" + ",\n".join(parts) + "\n}"


def tt3(f):
    """f(in_xy, out_xy) for the isotropic tree: the incident direction turned
    so that its opposite lies along +x."""
    def cell(c):
        sin_in = 1 - 2 * c[0]
        ox, oy = square_to_disk(c[1], c[2])
        return f((-sin_in, 0.0), (ox, oy))
    return cell


def tt4(f):
    def cell(c):
        ix, iy = square_to_disk(c[0], c[1])
        ox, oy = square_to_disk(c[2], c[3])
        return f((-ix, -iy), (ox, oy))
    return cell


def block(direction, tree):
    return f"""      <WavelengthDataBlock>
        <WavelengthDataDirection>{direction}</WavelengthDataDirection>
        <AngleBasis>LBNL/Shirley-Chiu</AngleBasis>
        <ScatteringDataType>BTDF</ScatteringDataType>
        <ScatteringData>
{tree}
        </ScatteringData>
      </WavelengthDataBlock>
"""


def document(name, structure, blocks):
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- {name}: written by capict's bsdf/testdata/make_trees.py -->
<WindowElement xmlns="http://windows.lbl.gov" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <WindowElementType>System</WindowElementType>
  <FileType>BSDF</FileType>
  <Optical>
    <Layer>
      <Material>
        <Name>{name}</Name>
        <Manufacturer>capict tests</Manufacturer>
        <Thickness unit="Millimeter">4</Thickness>
      </Material>
      <DataDefinition>
        <IncidentDataStructure>{structure}</IncidentDataStructure>
      </DataDefinition>
      <WavelengthData>
        <LayerNumber>System</LayerNumber>
        <Wavelength unit="Integral">Visible</Wavelength>
        <SourceSpectrum>CIE Illuminant D65 1nm.ssp</SourceSpectrum>
        <DetectorSpectrum>ASTM E308 1931 Y.dsp</DetectorSpectrum>
{''.join(blocks)}      </WavelengthData>
    </Layer>
  </Optical>
</WindowElement>
"""


def unused_half(k):
    """The upper half of a 3-D tree's incident coordinate is never looked up."""
    return "0" if k & 1 else None


def write(name, text):
    with open(name, "w") as f:
        f.write(text)


def main():
    lam = branch(3, 0, tt3(lambda i, o: 0.5 / math.pi), unused_half)
    write("lambert_tt3.xml", document("Lambertian 0.5", "TensorTree3",
                                      [block("Reflection Front", lam), block("Reflection Back", lam)]))

    trans = branch(3, 3, tt3(lambda i, o: 0.08 / math.pi + lobe(*i, *o, 0.60, 0.25, 0.25)), unused_half)
    refl = branch(3, 3, tt3(lambda i, o: 0.04 / math.pi + lobe(*i, *o, 0.06, 0.12, 0.12)), unused_half)
    write("frosted_tt3.xml", document("frosted pane", "TensorTree3",
                                      [block("Transmission Front", trans), block("Transmission Back", trans),
                                       block("Reflection Front", refl), block("Reflection Back", refl)]))

    trans = branch(4, 2, tt4(lambda i, o: 0.06 / math.pi + lobe(*i, *o, 0.40, 0.35, 0.12)))
    refl = branch(4, 2, tt4(lambda i, o: 0.05 / math.pi + lobe(*i, *o, 0.08, 0.35, 0.12)))
    write("aniso_tt4.xml", document("lenticular panel", "TensorTree4",
                                    [block("Transmission Front", trans), block("Transmission Back", trans),
                                     block("Reflection Front", refl), block("Reflection Back", refl)]))


if __name__ == "__main__":
    main()
