#!/usr/bin/env python3
"""The full-model sweep as a user would vectorize it with NumPy, the peer scripts/bench-full-model.sh
times `phugoid sweep` against: the Boeing 747 in power approach (NASA CR-2144 FC2, the data of
configs/boeing-747-approach.yaml) over ALTITUDES x SPEEDS, with the ISA, the CG trim by vectorized
Newton, the 5x5 A of the full model (docs/model.md §4.4), numpy.linalg.eigvals on the whole batch,
the modes sorted by modulus (height, phugoid, short period) and 8 columns to CSV, 9 digits.

usage: full_model_numpy.py OUT.csv [ALTITUDES SPEEDS]   (default 1000 1000: 0:9990:10 m x 100:299.8:0.2 m/s)
       full_model_numpy.py --check                       (prints the sea-level 165 kt modes)
"""
import sys

import numpy as np

G0, R, GAMMA_AIR = 9.80665, 287.05287, 1.4
FT, LB, KT = 0.3048, 0.45359237, 1852.0 / 3600.0
SLUG = LB * G0 / FT  # lbf s^2/ft

# CR-2144 FC2 (configs/boeing-747-approach.yaml)
m = 564032.0 * LB
S = 5500.0 * FT**2
c = 27.31 * FT
Iy = 32.3e6 * SLUG * FT**2
alpha_F = np.radians(-4.228993851)
CL0, CLa, CD0, k = 0.542942526, 5.70, 0.0377368421, 0.0521574206
n_V, n_rho = 0.0, 1.0
Cma, Cmad, Cmq, CLq, CLad, CLM, CmM, CDM = -1.26, -3.2, -20.8, 5.4, -6.7, -0.81, 0.27, 0.0


def isa(H):
    """Troposphere only (the grid stays below 11 km): T, rho, rho_H, a, a_H per metre."""
    L = -0.0065
    T = 288.15 + L * H
    p = 101325.0 * (T / 288.15) ** (-G0 / (R * L))
    rho = p / (R * T)
    rho_H = -(G0 / (R * T) + L / T)
    return T, rho, rho_H, np.sqrt(GAMMA_AIR * R * T), 0.5 * L / T


def trim(rho, V):
    """m g = q S [C_L + C_D tan(alpha + alpha_F)] for alpha, by Newton from the no-thrust-lift guess."""
    W, qS = m * G0, 0.5 * rho * V * V * S
    alpha = (W / qS - CL0) / CLa
    for _ in range(30):
        CL = CL0 + CLa * alpha
        CD = CD0 + k * CL * CL
        t = np.tan(alpha + alpha_F)
        f = qS * (CL + CD * t) - W
        df = qS * (CLa + 2.0 * k * CL * CLa * t + CD * (1.0 + t * t))
        step = f / df
        alpha = alpha - step
        if np.max(np.abs(step)) < 1e-15:
            break
    CL = CL0 + CLa * alpha
    CD = CD0 + k * CL * CL
    t = np.tan(alpha + alpha_F)
    return CL, CD, t, CL / CD + t


def full_A(H, V):
    T, rho, rho_H, a, a_H = isa(H)
    CL, CD, t, E = trim(rho, V)
    g = G0
    M = V / a
    sigma = rho * S * V / (2.0 * m)
    two_mu = 4.0 * m / (rho * S * c)
    kappa = rho * V * V * S * c / (2.0 * Iy)
    tau = c / (2.0 * V)
    Gg = g / (V * E)
    CDa = 2.0 * k * CL * CLa
    U_V = (n_V - 2.0) * Gg - sigma * M * CDM
    U_H = (n_rho - 1.0) * rho_H * Gg + sigma * M * a_H * CDM
    U_g = -g / V
    U_a = -(sigma * CDa + Gg * t)
    Gp_V = 2.0 * g / V + (n_V - 2.0) * Gg * t + sigma * M * CLM
    Gp_H = rho_H * (g / V + (n_rho - 1.0) * Gg * t) - sigma * M * a_H * CLM
    Gp_a = sigma * CLa + Gg
    Mp_V = kappa * M * CmM
    Mp_H = -kappa * M * a_H * CmM
    Mp_a = kappa * Cma
    Mp_q = kappa * tau * Cmq
    Mp_ad = kappa * tau * Cmad
    D = 1.0 + CLad / two_mu
    G_V, G_H, G_a = Gp_V / D, Gp_H / D, Gp_a / D
    G_q = (CLq + CLad) / (two_mu + CLad)
    A_q = 1.0 - G_q
    n = H.size
    A = np.zeros((n, 5, 5))
    A[:, 0, 0], A[:, 0, 1], A[:, 0, 2], A[:, 0, 3] = U_V, U_H, U_g, U_a
    A[:, 1, 2] = V
    A[:, 2, 0], A[:, 2, 1], A[:, 2, 3], A[:, 2, 4] = G_V, G_H, G_a, G_q
    A[:, 3, 0], A[:, 3, 1], A[:, 3, 3], A[:, 3, 4] = -G_V, -G_H, -G_a, A_q
    A[:, 4, 0] = Mp_V - Mp_ad * G_V
    A[:, 4, 1] = Mp_H - Mp_ad * G_H
    A[:, 4, 3] = Mp_a - Mp_ad * G_a
    A[:, 4, 4] = Mp_q + Mp_ad * A_q
    return A


def modes(A):
    """Eigenvalues sorted by modulus: [height, phugoid (2), short period (2)] for conventional spectra."""
    lam = np.linalg.eigvals(A)
    order = np.argsort(np.abs(lam), axis=1)
    lam = np.take_along_axis(lam, order, axis=1)
    s1 = lam[:, 0].real
    ph, sp = lam[:, 1], lam[:, 3]
    wn_ph, wn_sp = np.abs(ph), np.abs(sp)
    zeta_ph, zeta_sp = -ph.real / wn_ph, -sp.real / wn_sp
    with np.errstate(divide="ignore"):
        period = np.where(ph.imag != 0.0, 2.0 * np.pi / np.abs(ph.imag), np.nan)
    return s1, wn_ph, zeta_ph, period, wn_sp, zeta_sp


def main(argv):
    if argv[1:] == ["--check"]:
        s1, wn, z, T, wsp, zsp = modes(full_A(np.array([0.0]), np.array([165.0 * KT])))
        print(f"phugoid wn {wn[0]:.6g} zeta {z[0]:.6g}; short period {wsp[0]:.6g} {zsp[0]:.6g}; height {s1[0]:.6g}")
        return 0
    out = argv[1]
    na, nv = (int(argv[2]), int(argv[3])) if len(argv) > 3 else (1000, 1000)
    H = np.repeat(np.arange(na) * 10.0, nv)
    V = np.tile(100.0 + np.arange(nv) * 0.2, na)
    s1, wn, z, T, wsp, zsp = modes(full_A(H, V))
    table = np.column_stack([H, V, s1, wn, z, T, wsp, zsp])
    header = "altitude_m,speed_mps,s1_full,natural_frequency_full_rad_s,damping_ratio_full,period_full_s," \
             "sp_natural_frequency_rad_s,sp_damping_ratio"
    np.savetxt(out, table, fmt="%.9g", delimiter=",", header=header, comments="")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
