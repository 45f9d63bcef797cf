#!/usr/bin/python3
"""The compliant base's two checks through the command line (docs/validation.md, "Absorbing base").

    examples/absorbing-base/figures.py SLOPESPH OUT [--plot PNG]

Writes the scenario documents into OUT, runs each with `SLOPESPH run DOC --out OUT/NAME`, and prints
and draws what the verification test (tests/verification/absorbing_base_test.cc) checks, here with
gravity loading in front (the static reactions of a loaded layer):
  - an S pulse through a 20 m level layer (Vs = 100 m/s, one cycle of outcrop acceleration in 0.1 s):
    the layer's wave energy (K + U + potential energy, less its value when the shaking starts)
    against time, on the rigid and on the compliant base, under a weak gravity;
  - a 10 m layer on a half-space of Vr = 200 and 400 m/s (impedance ratio alpha = 0.5, 0.25): the
    steady-state surface / outcrop acceleration ratio of ramped sines against Kramer's (1996)
    |A| = 1 / sqrt(cos^2 kH + alpha^2 sin^2 kH).
Needs h5py and numpy (Debian's /usr/bin/python3) and, for --plot, matplotlib.
"""
import argparse
import json
import os
import subprocess
import sys

import h5py
import numpy as np

VS, RHO, NU = 100.0, 2000.0, 0.25  # m/s, kg/m^3, -
DP = 0.5  # m


def modulus(vs):
    return 2.0 * RHO * vs * vs * (1.0 + NU)  # E = 2 rho Vs^2 (1 + nu), Pa


def layer(height, base, motion, sample_interval, gravity=9.80665):
    return {
        "name": "absorbing-base check",
        "geometry": {"type": "polygon", "vertices_m": [[0, 0], [4 * DP, 0], [4 * DP, height],
                                                       [0, height]]},
        "material": {"density_kg_m3": RHO, "youngs_modulus_pa": modulus(VS), "poisson_ratio": NU,
                     "cohesion_peak_pa": 1e9, "cohesion_residual_pa": 1e9},
        "discretization": {"particle_spacing_m": DP, "side_boundary": "periodic"},
        "base": base,
        "gravity_loading": {"duration_s": 2.0, "damping_ratio": 0.05, "gravity_m_s2": gravity},
        "ground_motion": motion,
        "artificial_viscosity": {"alpha": 0, "beta": 0},
        "output": {"frame_interval_s": 100, "sample_interval_s": sample_interval,
                   "monitors": [{"name": "surface", "x_m": 2 * DP, "y_m": height - DP / 4}]},
    }


def run(slopesph, out, name, document):
    path = os.path.join(out, name + ".json")
    with open(path, "w") as f:
        json.dump(document, f, indent=1)
    subprocess.run([slopesph, "run", path, "--out", os.path.join(out, name), "--threads", "1"],
                   check=True, stdout=subprocess.DEVNULL)
    return os.path.join(out, name, "result.h5")


def pulse(slopesph, out, compliant):
    step, pulse_s, length = 0.001, 0.1, 0.7
    t = np.arange(0.0, length + step / 2, step)
    a = np.where(t <= pulse_s, 0.5 * np.sin(2 * np.pi * t / pulse_s), 0.0)
    motion = {"type": "record", "time_step_s": step, "acceleration_m_s2": list(a),
              "motion_at": "outcrop"}
    base = {"type": "compliant"} if compliant else {"type": "rigid"}
    # A weak gravity (0.01 m/s^2): the columns still take static reactions, and what is left of
    # gravity loading's settling (at full gravity some 10^3 J/m against the pulse's 1 J/m) drops out.
    h5 = run(slopesph, out, "pulse-" + base["type"], layer(20.0, base, motion, 0.002, 0.01))
    with h5py.File(h5, "r") as f:
        e = f["energy"]
        total = e["kinetic"][:] + e["strain"][:] - e["gravity_work"][:]  # K + U + potential
        return e["time_s"][:], total - total[0]


def amplification(slopesph, out, vr, f_hz):
    ramp, settle, window = 2 / f_hz, 6 / f_hz, 6 / f_hz  # s
    motion = {"type": "sine", "frequency_hz": f_hz, "amplitude_gal": 10.0,
              "duration_s": 2 * ramp + settle + window, "ramp_s": ramp}
    base = {"type": "compliant", "youngs_modulus_pa": modulus(vr)}
    h5 = run(slopesph, out, f"layer-vr{vr:.0f}-{f_hz:.2f}hz", layer(10.0, base, motion, 0.002))
    with h5py.File(h5, "r") as f:
        t = f["monitors/surface/time_s"][:]
        y = f["monitors/surface/acceleration"][:, 0]
    keep = (t >= ramp + settle) & (t <= ramp + settle + window)
    w = 2 * np.pi * f_hz
    basis = np.column_stack([np.sin(w * t[keep]), np.cos(w * t[keep])])
    (s, c), *_ = np.linalg.lstsq(basis, y[keep], rcond=None)
    return np.hypot(s, c) / 0.1  # 10 gal


def kramer(alpha, f_hz, height=10.0):
    kh = 2 * np.pi * f_hz * height / VS
    return 1 / np.sqrt(np.cos(kh) ** 2 + (alpha * np.sin(kh)) ** 2)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("slopesph")
    parser.add_argument("out")
    parser.add_argument("--plot")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    pulses = {}
    for compliant in (False, True):
        t, energy = pulse(args.slopesph, args.out, compliant)
        inside = energy[np.argmin(np.abs(t - 0.25))]
        left = energy[t >= 0.55].max()
        name = "compliant" if compliant else "rigid"
        print(f"S pulse, {name} base: {inside:.4g} J/m in the layer, {left:.4g} J/m after it left "
              f"({100 * left / inside:.3g} %)")
        pulses[name] = (t, energy)
    frequencies = [1.0, 1.5, 2.0, 2.2, 2.3, 2.4, 2.5, 2.6, 2.8, 3.0, 3.5, 4.0, 5.0]
    sweeps = {}
    for vr in (200.0, 400.0):
        alpha = VS / vr
        sweeps[vr] = [amplification(args.slopesph, args.out, vr, f) for f in frequencies]
        for f, a in zip(frequencies, sweeps[vr]):
            print(f"alpha = {alpha:.3g}, f = {f:.2f} Hz: |A| = {a:.4g}, Kramer {kramer(alpha, f):.4g}")
    if not args.plot:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, (t, energy) in pulses.items():
        left.plot(t, energy, label=f"{name} base")
    left.axvspan(0.1, 0.4, color="0.9", label="pulse wholly in the layer")
    left.set_xlabel("time since the shaking began, s")
    left.set_ylabel("wave energy in the layer, J/m")
    left.set_title("S pulse through a 20 m layer (dp 0.5 m)")
    left.legend()
    fine = np.linspace(0.5, 5.5, 400)
    for vr, colour in ((200.0, "C0"), (400.0, "C1")):
        alpha = VS / vr
        right.plot(fine, kramer(alpha, fine), colour, label=f"Kramer, alpha = {alpha:g}")
        right.plot(frequencies, sweeps[vr], colour + "o", label=f"SPH, alpha = {alpha:g}")
    right.axvline(VS / 40.0, color="0.6", ls="--", label="f1 = Vs / 4H")
    right.set_xlabel("frequency, Hz")
    right.set_ylabel("|surface / outcrop acceleration|")
    right.set_title("10 m layer on an elastic half-space (dp 0.5 m)")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.plot, dpi=110)
    print("wrote", args.plot)


if __name__ == "__main__":
    sys.exit(main())
