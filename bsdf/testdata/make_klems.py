#!/usr/bin/env python3
"""Writes the small Klems BSDF files the tests use (our own data, not
WINDOW's): run from this folder, `python3 make_klems.py`.

clear_glazing.xml  a clear-ish pane over the full Klems basis: specular
                   transmission and reflection on the matrix diagonal (the
                   through and mirror patches), falling off at grazing angles,
                   plus a little haze.
diffusing.xml      a diffusing panel over the half basis: a Lambertian part
                   and a broad forward lobe in transmission, matte reflection.
quarter_rows.xml   the quarter basis, incident data in rows, one distribution
                   given only from one side (Radiance reuses it).
"""
import math

BASES = {
    "LBNL/Klems Full": [(0, 1), (5, 8), (15, 16), (25, 20), (35, 24), (45, 24), (55, 24), (65, 16), (75, 12), (90, 0)],
    "LBNL/Klems Half": [(0, 1), (6.5, 8), (19.5, 12), (32.5, 16), (45.5, 20), (58.5, 12), (71.5, 8), (90, 0)],
    "LBNL/Klems Quarter": [(0, 1), (9, 8), (27, 12), (45, 12), (63, 8), (90, 0)],
}


def patches(name):
    """(theta_centre_deg, phi_centre_deg, projected solid angle) per patch."""
    rings = BASES[name]
    out = []
    for k in range(len(rings) - 1):
        t0, n = rings[k]
        t1 = rings[k + 1][0]
        c0, c1 = math.cos(math.radians(t0)), math.cos(math.radians(t1))
        ohm = math.pi * (c0 * c0 - c1 * c1) / n
        tc = 0.0 if n == 1 else 0.5 * (t0 + t1)
        for j in range(n):
            out.append((tc, 360.0 * j / n, ohm))
    return out


def vec(t, p):
    t, p = math.radians(t), math.radians(p)
    return (math.sin(t) * math.cos(p), math.sin(t) * math.sin(p), math.cos(t))


def block(direction, basis, rows):
    """rows[o][i]: one line per outgoing patch (IncidentDataStructure Columns)."""
    text = ",\n".join(" ".join("%.6g" % v for v in r) for r in rows)
    return f"""      <WavelengthDataBlock>
        <WavelengthDataDirection>{direction}</WavelengthDataDirection>
        <ColumnAngleBasis>{basis}</ColumnAngleBasis>
        <RowAngleBasis>{basis}</RowAngleBasis>
        <ScatteringDataType>BTDF</ScatteringDataType>
        <ScatteringData>
{text}
        </ScatteringData>
      </WavelengthDataBlock>
"""


def document(name, structure, blocks):
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- {name}: written by capict's bsdf/testdata/make_klems.py -->
<WindowElement xmlns="http://windows.lbl.gov" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <WindowElementType>System</WindowElementType>
  <FileType>BSDF</FileType>
  <Optical>
    <Layer>
      <Material>
        <Name>{name}</Name>
        <Manufacturer>capict tests</Manufacturer>
        <Thickness unit="Millimeter">6</Thickness>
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


def clear_glazing():
    basis = "LBNL/Klems Full"
    ps = patches(basis)
    n = len(ps)

    def diagonal(f, haze):
        rows = []
        for o in range(n):
            row = []
            for i in range(n):
                t = ps[i][0]
                v = haze
                if o == i:
                    v += f(t) / ps[i][2]
                row.append(v)
            rows.append(row)
        return rows

    tau = lambda t: 0.78 * (1 - (t / 90.0) ** 3)
    rho = lambda t: 0.08 + 0.6 * (t / 90.0) ** 6
    blocks = [block("Transmission Front", basis, diagonal(tau, 0.004)),
              block("Transmission Back", basis, diagonal(tau, 0.004)),
              block("Reflection Front", basis, diagonal(rho, 0.0)),
              block("Reflection Back", basis, diagonal(rho, 0.0))]
    return document("clear-ish glazing", "Columns", blocks)


def lobe_rows(basis, diffuse, peak, power, through):
    ps = patches(basis)
    rows = []
    for o in range(len(ps)):
        vo = vec(ps[o][0], ps[o][1])
        row = []
        for i in range(len(ps)):
            vi = vec(ps[i][0], ps[i][1])
            # Transmission: the lobe is around the through direction (the same
            # patch index); reflection: around the mirror one (also the same).
            c = sum(a * b for a, b in zip(vo, vi))
            row.append(diffuse / math.pi + peak * max(0.0, c) ** power)
        rows.append(row)
    return rows


def diffusing():
    basis = "LBNL/Klems Half"
    blocks = [block("Transmission Front", basis, lobe_rows(basis, 0.25, 0.35, 8, True)),
              block("Transmission Back", basis, lobe_rows(basis, 0.25, 0.35, 8, True)),
              block("Reflection Front", basis, lobe_rows(basis, 0.3, 0.0, 1, False)),
              block("Reflection Back", basis, lobe_rows(basis, 0.3, 0.0, 1, False))]
    return document("diffusing panel", "Columns", blocks)


def quarter_rows():
    basis = "LBNL/Klems Quarter"
    rows = lobe_rows(basis, 0.1, 0.5, 4, True)
    transposed = [list(r) for r in zip(*rows)]  # one line per incident patch
    blocks = [block("Transmission Front", basis, transposed),
              block("Reflection Back", basis, lobe_rows(basis, 0.05, 0.2, 16, False))]
    return document("quarter basis, rows", "Rows", blocks)


if __name__ == "__main__":
    for name, text in (("clear_glazing.xml", clear_glazing()), ("diffusing.xml", diffusing()),
                       ("quarter_rows.xml", quarter_rows())):
        with open(name, "w") as f:
            f.write(text)
