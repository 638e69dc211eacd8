#!/usr/bin/env python3
"""What a Python user would write: trimesh projection + shapely unary_union.

Computes the orthographic silhouette area of a mesh for the views of a grid, with the same
view convention as areagen (viewer direction in the body frame (x nose, y right wing, z
down): b = (cos el cos az, cos el sin az, -sin el); image axes up = d b / d el, right = -b x up).

Usage:
    pip install trimesh shapely numpy
    python3 tools/scripts/py_baseline.py models/c172.obj models/b738.obj --step-deg 30 \
        [--reference-dir /tmp/exact15]     # compare with areagen exact tables (<icao>.csv)

Prints per mesh: views, triangles, total and per-view seconds, and, with --reference-dir,
the largest relative deviation from areagen's table at the same cells.
"""
import argparse
import csv
import math
import os
import time

import numpy as np
import shapely
import trimesh


def basis(az_deg, el_deg):
    az, el = math.radians(az_deg), math.radians(el_deg)
    d = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), -math.sin(el)])
    up = np.array([-math.sin(el) * math.cos(az), -math.sin(el) * math.sin(az), -math.cos(el)])
    right = np.cross(-d, up)
    return right, up


def silhouette_area(mesh, az_deg, el_deg):
    right, up = basis(az_deg, el_deg)
    v = mesh.vertices
    p = np.stack([v @ right, v @ up], axis=1)
    tri = p[mesh.faces]  # (n, 3, 2)
    polys = shapely.polygons(tri)
    polys = polys[shapely.area(polys) > 0]
    return shapely.unary_union(polys).area


def views(step):
    for el in range(-90, 91, step):
        for az in range(0, 360, step):
            yield az, el


def read_table(path):
    with open(path) as f:
        r = csv.DictReader(f)
        return {(round(float(x["az_deg"])), round(float(x["el_deg"]))): float(x["a_ft"]) for x in r}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("meshes", nargs="+")
    ap.add_argument("--step-deg", type=int, default=30)
    ap.add_argument("--reference-dir")
    a = ap.parse_args()
    for path in a.meshes:
        mesh = trimesh.load(path, force="mesh", process=False)
        icao = os.path.splitext(os.path.basename(path))[0]
        vs = list(views(a.step_deg))
        t0 = time.perf_counter()
        areas = [silhouette_area(mesh, az, el) for az, el in vs]
        dt = time.perf_counter() - t0
        line = f"{icao}: {len(vs)} views, {len(mesh.faces)} triangles, {dt:.3f} s total, {1e3 * dt / len(vs):.2f} ms/view"
        if a.reference_dir:
            ref = read_table(os.path.join(a.reference_dir, icao + ".csv"))
            dev, worst = max((abs(x / ref[v] - 1), v) for v, x in zip(vs, areas))
            line += f", max |python/areagen - 1| = {100 * dev:.4f} % at (az, el) = {worst}"
        print(line, flush=True)


if __name__ == "__main__":
    main()
