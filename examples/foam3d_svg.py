#!/usr/bin/env python3
"""Picture of a 3D OpenFOAM case written by `granvisc collapse --openfoam DIR --openfoam-domain
quarter|slope` and run by its Allrun: the Lode angle of D on the symmetry plane y = 0 (sand cells,
alpha.sand >= 0.5; the granularDiagnostics function object's lodeAngle field) at one time, and the
deposit thickness h(x, y) = sum_z alpha.sand dz seen from above at another (the last by default).

    python3 examples/foam3d_svg.py DIR [--lode-time T] [--deposit-time T] > picture.svg

Reads the ascii fields of the (reconstructed) time folders and the box of system/blockMeshDict
(one block of cubic cells, as granvisc writes it); no other dependency than Python 3.
"""
import argparse
import math
import re
import sys
from pathlib import Path


def internal_field(path):
    text = path.read_text()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", text)
    if m:
        n = int(m.group(1))
        vals = text[m.end():].split(None, n)[:n]
        return [float(v.strip("()")) for v in vals]
    m = re.search(r"internalField\s+uniform\s+([-+0-9.eE]+)", text)
    if m:
        return float(m.group(1))
    sys.exit(f"foam3d_svg: cannot read internalField of {path}")


def box(case):
    text = (case / "system" / "blockMeshDict").read_text()
    verts = re.findall(r"^\s*\(([-+0-9.eE]+) ([-+0-9.eE]+) ([-+0-9.eE]+)\)", text, re.M)
    cells = re.search(r"hex \(0 1 2 3 4 5 6 7\) \((\d+) (\d+) (\d+)\)", text)
    if len(verts) != 8 or not cells:
        sys.exit("foam3d_svg: expected granvisc's one-block 3D blockMeshDict (quarter or slope domain)")
    lx, ly, lz = float(verts[2][0]), float(verts[2][1]), float(verts[4][2])
    nx, ny, nz = (int(v) for v in cells.groups())
    return lx, ly, lz, nx, ny, nz


def lode_colour(theta):
    """Blue (-30 deg, triaxial compression) - white (0, isochoric shear) - red (+30 deg, extension)."""
    t = max(-1.0, min(1.0, theta / 30.0))
    if t < 0:
        r, g, b = 1 + t, 1 + 0.6 * t, 1.0
    else:
        r, g, b = 1.0, 1 - 0.6 * t, 1 - t
    return "#%02x%02x%02x" % (int(255 * r), int(255 * g), int(255 * b))


def height_colour(f):
    f = max(0.0, min(1.0, f))
    return "#%02x%02x%02x" % (int(255 * (1 - 0.75 * f)), int(255 * (1 - 0.55 * f)), int(255 * (1 - 0.2 * f)))


def time_folder(case, t):
    times = sorted((float(p.name), p) for p in case.iterdir() if p.is_dir() and re.fullmatch(r"[0-9.eE+-]+", p.name)
                   and float(p.name) > 0)
    if not times:
        sys.exit(f"foam3d_svg: no time folders in {case} (run its Allrun first)")
    if t is None:
        return times[-1][1]
    return min(times, key=lambda x: abs(x[0] - t))[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case", type=Path)
    ap.add_argument("--lode-time", type=float, default=0.2, help="time of the Lode-angle section [s] (nearest written)")
    ap.add_argument("--deposit-time", type=float, default=None, help="time of the deposit [s] (default: the last)")
    a = ap.parse_args()
    lx, ly, lz, nx, ny, nz = box(a.case)
    h = lx / nx
    tl = time_folder(a.case, a.lode_time)
    td = time_folder(a.case, a.deposit_time)
    alpha_l = internal_field(tl / "alpha.sand")
    if not (tl / "lodeAngle").exists():
        sys.exit(f"foam3d_svg: no lodeAngle in {tl}: the case needs the granularDiagnostics function object")
    lode = internal_field(tl / "lodeAngle")
    alpha_d = internal_field(td / "alpha.sand")

    scale = 900.0 / lx  # px per m
    pad, gap = 40, 50
    w1, h1 = lx * scale, lz * scale
    w2, h2 = lx * scale, ly * scale
    width, height = w1 + 2 * pad + 160, pad + h1 + gap + h2 + pad + 20
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0f}" height="{height:.0f}" '
           f'font-family="sans-serif" font-size="13">',
           f'<rect width="100%" height="100%" fill="white"/>',
           f'<text x="{pad}" y="{pad - 14}">Lode angle of D on the symmetry plane y = 0, t = {tl.name} s '
           f'(sand cells; blue -30 deg compression, white 0 isochoric shear, red +30 deg extension)</text>']
    # panel 1: x-z section, cells j = 0
    y0 = pad
    for l in range(nz):
        for i in range(nx):
            k = i + nx * (0 + ny * l)
            if alpha_l[k] < 0.5:
                continue
            x = pad + i * h * scale
            y = y0 + h1 - (l + 1) * h * scale
            out.append(f'<rect x="{x:.2f}" y="{y:.2f}" width="{h * scale + 0.3:.2f}" height="{h * scale + 0.3:.2f}" '
                       f'fill="{lode_colour(lode[k])}"/>')
    out.append(f'<rect x="{pad}" y="{y0}" width="{w1:.2f}" height="{h1:.2f}" fill="none" stroke="black"/>')
    # colour bar
    for s in range(61):
        out.append(f'<rect x="{pad + w1 + 30}" y="{y0 + h1 - (s + 1) * h1 / 61:.2f}" width="18" '
                   f'height="{h1 / 61 + 0.5:.2f}" fill="{lode_colour(s - 30)}"/>')
    for v in (-30, 0, 30):
        out.append(f'<text x="{pad + w1 + 52}" y="{y0 + h1 - (v + 30) / 60 * h1 + 4:.1f}">{v} deg</text>')

    # panel 2: deposit thickness from above
    hd = [[sum(alpha_d[i + nx * (j + ny * l)] for l in range(nz)) * h for i in range(nx)] for j in range(ny)]
    hmax = max(max(r) for r in hd) or 1.0
    y2 = pad + h1 + gap
    out.append(f'<text x="{pad}" y="{y2 - 14}">Deposit thickness h(x, y) at t = {td.name} s, from above '
               f'(max {1e3 * hmax:.1f} mm; the symmetry plane y = 0 at the top edge)</text>')
    for j in range(ny):
        for i in range(nx):
            if hd[j][i] < 1e-3:
                continue
            out.append(f'<rect x="{pad + i * h * scale:.2f}" y="{y2 + j * h * scale:.2f}" '
                       f'width="{h * scale + 0.3:.2f}" height="{h * scale + 0.3:.2f}" '
                       f'fill="{height_colour(hd[j][i] / hmax)}"/>')
    out.append(f'<rect x="{pad}" y="{y2}" width="{w2:.2f}" height="{h2:.2f}" fill="none" stroke="black"/>')
    for s in range(21):
        out.append(f'<rect x="{pad + w1 + 30}" y="{y2 + h2 - (s + 1) * h2 / 21:.2f}" width="18" '
                   f'height="{h2 / 21 + 0.5:.2f}" fill="{height_colour(s / 20)}"/>')
    out.append(f'<text x="{pad + w1 + 52}" y="{y2 + 4}">{1e3 * hmax:.0f} mm</text>')
    out.append(f'<text x="{pad + w1 + 52}" y="{y2 + h2 + 4}">1 mm</text>')
    out.append(f'<text x="{pad}" y="{height - 12}">{a.case.name}: {nx} x {ny} x {nz} cells of {1e3 * h:g} mm; '
               f'x to {lx:g} m, y to {ly:g} m, z to {lz:g} m</text>')
    out.append("</svg>")
    print("\n".join(out))


if __name__ == "__main__":
    main()
