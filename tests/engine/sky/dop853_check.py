#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The sky computed another way: the same n-body problem (the GMs of resources/sky/bodies.json,
the states `ofs-cli ephemeris` starts from, the Earth's J2 on the Moon about the Earth's IAU pole
at the epoch) integrated by SciPy's DOP853 (an explicit adaptive
Runge-Kutta of order 8, Hairer's, nothing in common with the engine's symplectic fixed-step
method), compared with the engine's ephemeris after DAYS days. Exit 0 when every body agrees
within TOLERANCE metres.

    dop853_check.py OFS_CLI BODIES_JSON [--days 30] [--tolerance-m 10]
"""
import argparse
import json
import subprocess
import sys

import numpy as np
from scipy.integrate import solve_ivp


def ephemeris(cli, after_s):
    out = subprocess.run([cli, "ephemeris", "--after-s", repr(after_s), "--json", "-"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cli")
    parser.add_argument("bodies")
    parser.add_argument("--days", type=float, default=30.0)
    parser.add_argument("--tolerance-m", type=float, default=10.0)
    args = parser.parse_args()

    catalogue = {b["id"]: b for b in json.load(open(args.bodies))["bodies"]}
    gm_by_id = {i: b["gm_km3ps2"] for i, b in catalogue.items()}
    start = ephemeris(args.cli, 0.0)
    # The Earth's pole at the epoch: alpha0 + alpha1 T, delta0 + delta1 T (T centuries of TDB).
    earth = catalogue[3]
    centuries = (start["epoch_jd_tdb"] - 2451545.0) / 36525.0
    ra = np.radians(earth["rotation"]["pole_ra_deg"][0] + earth["rotation"]["pole_ra_deg"][1] * centuries)
    dec = np.radians(earth["rotation"]["pole_dec_deg"][0] + earth["rotation"]["pole_dec_deg"][1] * centuries)
    pole = np.array([np.cos(dec) * np.cos(ra), np.cos(dec) * np.sin(ra), np.sin(dec)])
    j2 = earth["j2"]["value"]
    radius = earth["j2"]["reference_radius_km"]
    ids = [b["id"] for b in start["bodies"]]
    gm = np.array([gm_by_id[i] for i in ids])
    q0 = np.array([b["position_km"] for b in start["bodies"]])
    v0 = np.array([b["velocity_kmps"] for b in start["bodies"]])
    n = len(ids)

    def rhs(_t, y):
        q = y[: 3 * n].reshape(n, 3)
        d = q[None, :, :] - q[:, None, :]  # d[i, j] = q_j - q_i
        r2 = np.einsum("ijk,ijk->ij", d, d)
        np.fill_diagonal(r2, 1.0)
        inv3 = r2 ** -1.5
        np.fill_diagonal(inv3, 0.0)
        a = np.einsum("ij,ijk->ik", inv3 * gm[None, :], d)
        # The Earth's oblateness pulls the Moon (and the Moon the Earth back).
        e, m = ids.index(3), ids.index(4)
        r = q[m] - q[e]
        rr = np.linalg.norm(r)
        z = r.dot(pole) / rr
        pull = -1.5 * j2 * gm[e] * radius ** 2 / rr ** 4 * ((1 - 5 * z * z) * r / rr + 2 * z * pole)
        a[m] += pull
        a[e] -= gm[m] / gm[e] * pull
        return np.concatenate([y[3 * n:], a.ravel()])

    t_end = args.days * 86400.0
    solution = solve_ivp(rhs, (0.0, t_end), np.concatenate([q0.ravel(), v0.ravel()]),
                         method="DOP853", rtol=1e-13, atol=1e-9)
    if not solution.success:
        print("DOP853 failed:", solution.message)
        return 2
    q_dop = solution.y[: 3 * n, -1].reshape(n, 3)
    ours = ephemeris(args.cli, t_end)
    worst = 0.0
    print(f"after {args.days:g} days, the engine's ephemeris against DOP853 "
          f"({solution.nfev} evaluations), metres:")
    for k, body in enumerate(ours["bodies"]):
        error_m = 1000.0 * float(np.linalg.norm(np.array(body["position_km"]) - q_dop[k]))
        worst = max(worst, error_m)
        print(f"  {body['name']:<8} {error_m:10.3f}")
    print(f"worst {worst:.3f} m (tolerance {args.tolerance_m:g} m)")
    return 0 if worst <= args.tolerance_m else 1


if __name__ == "__main__":
    sys.exit(main())
