#!/usr/bin/python3
"""The exact linear solution of forced surge in a rectangular tank (potential flow in the tank's frame), against
which a computed surge separates the scheme from the physics.

In the tank's frame (origin at the left wall, xi in [0, L], still depth h) the fluid feels the body force -X''(t).
With eta = sum_n a_n(t) cos(k_n xi), k_n = n pi / L, omega_n^2 = g k_n tanh(k_n h), the free-surface conditions
eta_t = phi_z and phi_t + g eta + (xi - L/2) X'' = 0 give for each mode

    a_n'' + omega_n^2 a_n = -(omega_n^2 / g) c_n X''(t),   c_n = -4 L / (n pi)^2 for odd n, 0 for even n,

c_n being the cosine coefficients of xi - L/2. A tank that starts at rest with a still surface has a_n = a_n' = 0
at t = 0. The modes are integrated by RK4 (steps of 1/40 of the shortest period kept), so any drive X''(t) can be
used; `drive` gives the solver's (sine with a half-cosine ramp, src/scenes/slosh.c).

  scripts/slosh_linear.py [--L 1.73] [--h 0.6] [--A 0.032] [--T 1.3] [--phase 90] [--ramp 0] [--x 0.05]
                          [--tfinal 10] [--modes 41]    prints t, eta at x (m) every 0.01 s
  scripts/slosh_linear.py --check    checks itself (the ctest slosh_linear_theory): the modes' forcing
                          coefficients sum to x - L/2, and RK4 agrees with the closed form
"""
import sys
import argparse

import numpy as np


def drive(A, T, phase_deg=90.0, ramp=0.0):
    """X''(t) of the solver's surge X = A r(t) sin(2 pi t / T + phase), r a half-cosine ramp over `ramp` s."""
    w, ph = 2 * np.pi / T, np.radians(phase_deg)

    def acc(t):
        t = np.asarray(t, dtype=float)
        s, c = np.sin(w * t + ph), np.cos(w * t + ph)
        r, r1, r2 = np.ones_like(t), np.zeros_like(t), np.zeros_like(t)
        if ramp > 0:
            k, m = np.pi / ramp, t < ramp
            r = np.where(m, 0.5 * (1 - np.cos(k * t)), 1.0)
            r1 = np.where(m, 0.5 * k * np.sin(k * t), 0.0)
            r2 = np.where(m, 0.5 * k * k * np.cos(k * t), 0.0)
        return A * (r2 * s + 2 * r1 * w * c - r * w * w * s)

    return acc


def modes(L, h, g=9.81, n=41):
    """Wavenumbers, frequencies and forcing coefficients of the odd modes 1, 3, ..., n (the even ones are not
    forced by surge)."""
    m = np.arange(1, n + 1, 2, dtype=float)
    k = m * np.pi / L
    om2 = g * k * np.tanh(k * h)
    c = -4 * L / (m * np.pi) ** 2
    return k, om2, c


def surge_eta(x, t, L, h, acc, g=9.81, n=41):
    """Elevation (m) at the points x (m from the left wall) at the increasing times t (s, from 0), for the tank
    acceleration acc(t) (m/s^2), the tank at rest and the surface still at t = 0."""
    k, om2, c = modes(L, h, g, n)
    f = -(om2 / g) * c  # a_n'' = -om2 a_n + f_n X''(t)
    t = np.asarray(t, dtype=float)
    dt_max = 2 * np.pi / np.sqrt(om2[-1]) / 40
    a, v = np.zeros_like(k), np.zeros_like(k)
    out = np.zeros((len(t), len(np.atleast_1d(x))))
    shape = np.cos(np.outer(np.atleast_1d(x), k))  # (points, modes)
    tc = 0.0
    for i, ti in enumerate(t):
        while tc < ti - 1e-12:
            dt = min(dt_max, ti - tc)
            # RK4 on (a, v)
            def rhs(tt, a_, v_):
                return v_, -om2 * a_ + f * acc(tt)
            k1a, k1v = rhs(tc, a, v)
            k2a, k2v = rhs(tc + dt / 2, a + dt / 2 * k1a, v + dt / 2 * k1v)
            k3a, k3v = rhs(tc + dt / 2, a + dt / 2 * k2a, v + dt / 2 * k2v)
            k4a, k4v = rhs(tc + dt, a + dt * k3a, v + dt * k3v)
            a = a + dt / 6 * (k1a + 2 * k2a + 2 * k3a + k4a)
            v = v + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
            tc += dt
        out[i] = shape @ a
    return out[:, 0] if np.ndim(x) == 0 else out


def surge_eta_sine(x, t, L, h, A, T, phase_deg=90.0, g=9.81, n=41):
    """The same for the unramped drive in closed form (a check on surge_eta): for X'' = -A w^2 sin(w t + phi),
    a_n = F_n / (om_n^2 - w^2) (sin(w t + phi) - sin(phi) cos(om_n t) - (w / om_n) cos(phi) sin(om_n t)),
    F_n = -f_n A w^2."""
    k, om2, c = modes(L, h, g, n)
    f = -(om2 / g) * c
    w, ph = 2 * np.pi / T, np.radians(phase_deg)
    om = np.sqrt(om2)
    t = np.asarray(t, dtype=float)[:, None]
    an = (-f * A * w * w / (om2 - w * w)) * (np.sin(w * t + ph) - np.sin(ph) * np.cos(om * t)
                                             - (w / om) * np.cos(ph) * np.sin(om * t))
    return an @ np.cos(k * x)


def check():
    """Self-checks against what is known exactly; returns a list of failures."""
    fails = []
    L, h = 1.73, 0.6
    k, _, c = modes(L, h, n=2001)
    for x in (0.1, 0.5, 1.2):  # the cosine series of x - L/2 (away from the walls, where it converges slowly)
        v = float(np.sum(c * np.cos(k * x)))
        if abs(v - (x - L / 2)) > 1e-3:
            fails.append(f'the cosine series of x - L/2 at x = {x}: {v:.5f}, expected {x - L / 2:.5f}')
    t = np.arange(0, 5.0 + 1e-9, 0.01)
    for phase in (90.0, 0.0, 37.0):
        a = surge_eta(0.05, t, L, h, drive(0.032, 1.3, phase, 0.0))
        b = surge_eta_sine(0.05, t, L, h, 0.032, 1.3, phase)
        if np.max(np.abs(a - b)) > 1e-5:
            fails.append(f'RK4 against the closed form, phase {phase}: {np.max(np.abs(a - b)):.2e} m apart')
    e0 = surge_eta(0.05, t, L, h, drive(0.032, 1.3, 90.0, 1.3))
    if abs(e0[0]) > 1e-12 or not np.all(np.isfinite(e0)) or np.max(np.abs(e0)) < 0.01:
        fails.append('the ramped drive: the surface must start still and then move')
    return fails


if __name__ == '__main__':
    if '--check' in sys.argv:
        f = check()
        print('\n'.join(f'FAIL: {x}' for x in f) if f else 'slosh_linear: the cosine series and the closed form agree; PASS')
        sys.exit(1 if f else 0)
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--L', type=float, default=1.73)
    ap.add_argument('--h', type=float, default=0.6)
    ap.add_argument('--A', type=float, default=0.032)
    ap.add_argument('--T', type=float, default=1.3)
    ap.add_argument('--phase', type=float, default=90.0)
    ap.add_argument('--ramp', type=float, default=0.0)
    ap.add_argument('--x', type=float, default=0.05)
    ap.add_argument('--tfinal', type=float, default=10.0)
    ap.add_argument('--modes', type=int, default=41)
    a = ap.parse_args()
    t = np.arange(0, a.tfinal + 1e-9, 0.01)
    eta = surge_eta(a.x, t, a.L, a.h, drive(a.A, a.T, a.phase, a.ramp), n=a.modes)
    print('t_s,eta_m')
    for ti, e in zip(t, eta):
        print(f'{ti:.2f},{e:.6f}')
