#!/usr/bin/env python3
"""The paper (Li, Cao, Li 2018) reproduced with our FMUs: every table and figure of
sections 2.2, 4 and 5 beside our own numbers, written to target/paper/ (REPORT.md and
PNG figures). Committed copies live in docs/paper/; tests/test_paper_report.py checks
that they match what this script writes now.

    .venv/bin/python tools/paper_report.py [--out DIR]

Needs target/fmu/*.fmu (`cargo run --release -p build-fmu`). The numbers in the tables
are the FMUs' own calculated parameters and co-simulations; the curves of Figs. 1, 5
and 6 are eqs. 6 and 38 evaluated with numpy.
"""

from __future__ import annotations

import argparse
import math
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))

from shipcosim import Fmu, closed_loop  # noqa: E402
from shipcosim.metrics import turn_metrics  # noqa: E402

SHIP = ROOT / "target" / "fmu" / "NomotoShip.fmu"
AUTOPILOT = ROOT / "target" / "fmu" / "LadrcAutopilot.fmu"
DEG = math.pi / 180
# Table 5: draft [m] -> (K [1/s], T [s]), loadingCondition 1..9 in this order.
LOADING = {6.3: (0.1385, 166.191), 6.8: (0.1663, 202.6424), 8.0: (0.412, 525.1182),
           9.5: (0.4359, 616.5128), 10.0: (0.2285, 343.1596), 10.5: (0.1567, 248.712),
           10.9: (0.1258, 215.5702), 11.4: (0.1033, 185.6271), 12.8: (0.0702, 141.6738)}
K_FULL, T_FULL = LOADING[12.8]
# The paper's controller: LadrcAutopilot with the wave filter off.
PAPER_GAINS = dict(waveFilter=False, observerBandwidth=0.3, controlBandwidth=0.04, servoRateLimit=0.05, servoGain=20.0)
BANDWIDTHS = (0.01, 0.1, 1.0, 10.0)
# The paper's printed numbers.
PAPER_TABLE1 = {3: 0.725, 4: 0.628, 5: 0.562, 6: 0.513, 7: 0.475}
PAPER_TABLE2 = {0.01: (0.0047, 0.0626, 0.4359, 1.6061), 0.1: (0.0168, 0.1681, 0.5037, 1.64),
                1.0: (0.0154, 0.3273, 0.7889, 1.7329), 10.0: (0.0151, 0.3734, 1.2372, 0.0588)}
PAPER_TABLE3 = {2: (74037, 89.96), 4: (147940, 89.91), 8: (295730, 89.81), 16: (591330, 89.62),
                32: (1182500, 89.22)}
PAPER_TABLE4 = {2: (18544, 89.97), 4: (9272.2, 89.94), 8: (4636.1, 89.88), 16: (2318, 89.77),
                32: (1159, 89.53)}
ANALYSIS = ("closedLoopBandwidth", "gainMargin", "gainMarginExists", "phaseCrossoverFrequency",
            "lowerGainMargin", "lowerPhaseCrossoverFrequency", "phaseMargin", "gainCrossoverFrequency",
            "closedLoopStable", "largestClosedLoopPoleRealPart", "maxControlBandwidth",
            "tunedObserverBandwidth", "tunedControlBandwidth", "tunedControlGain",
            "tunedServoRateLimit", "tunedServoGain",
            # The loop as implemented (observer fed with the measured rudder, servo law).
            "implementedPhaseMargin", "implementedGainCrossoverFrequency", "implementedGainMargin",
            "implementedGainMarginExists", "implementedLowerGainMargin", "implementedShipGainMargin",
            "implementedLowerShipGainMargin", "implementedClosedLoopStable",
            "implementedLargestClosedLoopPoleRealPart")
# K factors between the paper loop's and the implemented loop's limits, and around the latter.
SMALL_SIGNAL_FACTORS = (2.5, 3.0, 3.5, 3.6, 3.8, 4.0)


def autopilot_analysis(**parameters):
    """The autopilot's calculated parameters after initialization with `parameters`."""
    with Fmu(str(AUTOPILOT)) as fmu:
        fmu.initialize(0.0, **parameters)
        return fmu.get_many(ANALYSIS)


def ship_values(names, **parameters):
    with Fmu(str(SHIP)) as fmu:
        fmu.initialize(0.0, **parameters)
        return fmu.get_many(names)


def complementary_sensitivity(w, K, T, wc, wo, b0, TE=2.5, misprinted=False):
    """|L/(1+L)| of eq. 38, L = C Gp with the corrected eq. 40 (PAPER-NOTES section 4), or
    with eq. 40 as printed (no wo^3 in Cn2, 3 wo^3 in Cd0)."""
    s = 1j * w
    n2 = 3 * wc**2 * wo + 6 * wc * wo**2 + (0 if misprinted else wo**3)
    n1, n0 = 3 * wc**2 * wo**2 + 2 * wc * wo**3, wc**2 * wo**3
    d1, d0 = 2 * wc + 3 * wo, wc**2 + (3 * wo**3 if misprinted else 3 * wo**2) + 6 * wc * wo
    L = K * (n2 * s**2 + n1 * s + n0) / (b0 * s * (s**2 + d1 * s + d0) * (TE * s + 1) * (T * s + 1) * s)
    return np.abs(L / (1 + L))


def pm_spectrum(w, hs):
    """Pierson-Moskowitz S(w) of eq. 6."""
    return 8.1e-3 * 9.81**2 * w**-5.0 * np.exp(-3.11 / hs**2 * w**-4.0)


def highest_minus_3_db(**loop):
    """The highest -3 dB crossing of eq. 38 on a dense grid (for the misprinted eq. 40)."""
    w = np.logspace(-4, 1.5, 200001)
    below = complementary_sensitivity(w, **loop) < 0.5**0.5
    return w[np.nonzero(np.diff(below))[0][-1] + 1]


def figure(path, draw):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=100)
    draw(ax)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, metadata={"Software": None})
    plt.close(fig)


def gm_text(a, key="gainMargin"):
    if key == "gainMargin" and not a["gainMarginExists"]:
        return "none" if a["closedLoopStable"] else "- (unstable)"
    if a[key] == 0:
        return "none" if a["closedLoopStable"] else "- (unstable)"
    freq = a["phaseCrossoverFrequency" if key == "gainMargin" else "lowerPhaseCrossoverFrequency"]
    return f"{a[key]:.3f} ({20 * math.log10(a[key]):+.1f} dB) at {freq:.4f}"


def margins_row(a):
    stable = "yes" if a["closedLoopStable"] else "**no**"
    return (f"{stable} | {a['largestClosedLoopPoleRealPart']:+.4f} | {gm_text(a)} | "
            f"{gm_text(a, 'lowerGainMargin')} | {a['phaseMargin'] / DEG:.1f} at {a['gainCrossoverFrequency']:.4f}")


def implemented_row(a):
    """The implemented loop's columns: stable, the K range (factors on this ship's K), the
    phase margin at the rudder demand."""
    if not a["implementedClosedLoopStable"]:
        return f"**no** ({a['implementedLargestClosedLoopPoleRealPart']:+.4f}) | - | -"
    lower, upper = a["implementedLowerShipGainMargin"], a["implementedShipGainMargin"]
    k_range = f"{lower:.3f} to {upper:.3f}" if lower and upper else f"{lower:.3f} to {upper:.3f} (0: none)"
    return (f"yes | {k_range} | {a['implementedPhaseMargin'] / DEG:.1f} at"
            f" {a['implementedGainCrossoverFrequency']:.4f}")


def small_step_run(K, T, b0, step=0.002):
    """A small setpoint step (the tanh of the servo law stays linear), calm, 1200 s: the
    largest |heading error| over 300-400 s and over 1100-1200 s."""
    r = closed_loop(SHIP, AUTOPILOT, stop_time=1200, step=0.1, setpoint=step,
                    ship_parameters=dict(loadingCondition=0, nomotoGain=K, nomotoTimeConstant=T),
                    autopilot_parameters=dict(PAPER_GAINS, controlGain=b0),
                    ship_outputs=("heading",), autopilot_outputs=("rudderCommand",))
    error, t = np.abs(np.unwrap(r["heading"]) - step), r["time"]
    return error[(t >= 300) & (t < 400)].max(), error[t >= 1100].max()


def scaled_run(K, T, b0):
    """The paper's loop (1 rad step, calm, 1200 s) on a ship with (K, T), b0 fixed."""
    r = closed_loop(SHIP, AUTOPILOT, stop_time=1200, step=0.1, setpoint=1.0,
                    ship_parameters=dict(loadingCondition=0, nomotoGain=K, nomotoTimeConstant=T),
                    autopilot_parameters=dict(PAPER_GAINS, controlGain=b0))
    heading = np.unwrap(r["heading"])
    tail = r["time"] >= 900
    m = turn_metrics(r["time"], heading, r["rudderAngle"], 1.0)
    return (f"{m['overshoot'] / DEG:.1f} | {np.max(np.abs(heading[tail] - 1.0)) / DEG:.2f} | "
            f"{np.ptp(r['rudderAngle'][tail]) / DEG:.1f}")


def section_waves(out, lines):
    lines += ["## Table 1 and Fig. 1: the Pierson-Moskowitz sea (section 2.2)", "",
              "NomotoShip's calculated parameters `wavePeakFrequency` (eq. 9) and `waveGain`"
              " (Kw = 2 lambda wp sqrt(S(wp)), lambda = 0.2567).", "",
              "| Hs m | wp rad/s, paper | wp rad/s, ours | Kw, ours |", "|---|---|---|---|"]
    for hs, paper in PAPER_TABLE1.items():
        v = ship_values(("wavePeakFrequency", "waveGain"), significantWaveHeight=float(hs))
        lines.append(f"| {hs} | {paper} | {v['wavePeakFrequency']:.3f} | {v['waveGain']:.3f} |")
    lines += ["", "Table 1 agrees to the printed digits. The paper prints Kw = 0.743 for Hs = 7 m;"
              " the formula gives the value above (PAPER-NOTES section 2).", ""]
    w = np.linspace(0.2, 2.0, 500)
    figure(out / "fig1_spectra.png", lambda ax: (
        [ax.plot(w, pm_spectrum(w, hs), label=f"Hs = {hs} m") for hs in PAPER_TABLE1],
        ax.axvline(0.33, color="k", ls="--", lw=0.8, label="0.33 rad/s"),
        ax.set(xlabel="w [rad/s]", ylabel="S(w) [m^2 s]", title="Fig. 1: Pierson-Moskowitz spectra (eq. 6)")))
    lines += ["![Fig. 1](fig1_spectra.png)", ""]


def section_bandwidth(out, lines):
    lines += ["## Table 2: closed-loop cut-off frequency (section 4.1)", "",
              "`closedLoopBandwidth` of the autopilot FMU: the highest frequency where |L/(1+L)| of"
              " eq. 38 is -3 dB, full load (K = 0.0702, T = 141.67 s, T_E = 2.5 s), b0 = 0.00065"
              " (the paper's set). Each cell: ours / paper [rad/s]; * = the closed loop is unstable.", "",
              "| wc \\ wo | " + " | ".join(f"{wo:g}" for wo in BANDWIDTHS) + " |", "|---" * 5 + "|"]
    deviation = {"paper": [], "K/T": []}
    low_column = []
    for wc in BANDWIDTHS:
        cells = []
        for wo, paper in zip(BANDWIDTHS, PAPER_TABLE2[wc]):
            a = autopilot_analysis(shipGain=K_FULL, shipTimeConstant=T_FULL, observerBandwidth=wo,
                                   controlBandwidth=wc, controlGain=0.00065)
            other = autopilot_analysis(shipGain=K_FULL, shipTimeConstant=T_FULL, observerBandwidth=wo,
                                       controlBandwidth=wc, controlGain=K_FULL / T_FULL)
            cells.append(f"{a['closedLoopBandwidth']:.4f}{'' if a['closedLoopStable'] else '*'} / {paper}")
            if wo == 0.01:
                low_column.append(a["closedLoopBandwidth"] / paper)
            elif (wc, wo) != (10.0, 10.0):
                deviation["paper"].append(a["closedLoopBandwidth"] / paper - 1)
                deviation["K/T"].append(other["closedLoopBandwidth"] / paper - 1)
        lines.append(f"| {wc:g} | " + " | ".join(cells) + " |")
    span = {k: (100 * min(v), 100 * max(v)) for k, v in deviation.items()}
    lines += ["", f"For wo >= 0.1 (less the wc = wo = 10 entry) ours are {span['paper'][0]:+.1f} % to"
              f" {span['paper'][1]:+.1f} % from the paper's; with b0 = K/T instead of 0.00065 they"
              f" would be {span['K/T'][0]:+.1f} % to {span['K/T'][1]:+.1f} %, so the paper seems to have"
              f" used b0 = 0.00065 here. The wo = 0.01 column is {min(low_column):.1f}x to"
              f" {max(low_column):.1f}x the paper's, which we cannot explain from eq. 38. The paper's wc = 10, wo = 10 entry (0.0588) breaks the trend"
              " of its row and column: eq. 38 gives the value above. Four of the sixteen pairs close an"
              " unstable loop, which the paper does not say.", "",
              "### The two -3 dB figures of section 4.1", "",
              "| wo | wc | paper rad/s | ours rad/s (b0 = K/T, full load) | difference |", "|---|---|---|---|---|"]
    misprinted = []
    for wc, paper in ((0.04, 0.267), (0.08, 0.313)):
        a = autopilot_analysis(shipGain=K_FULL, shipTimeConstant=T_FULL, observerBandwidth=0.3,
                               controlBandwidth=wc, controlGain=K_FULL / T_FULL)
        bw = a["closedLoopBandwidth"]
        lines.append(f"| 0.3 | {wc} | {paper} | {bw:.4f} | {100 * (bw / paper - 1):+.2f} % |")
        misprinted.append(highest_minus_3_db(K=K_FULL, T=T_FULL, wc=wc, wo=0.3, b0=K_FULL / T_FULL,
                                             misprinted=True))
    lines += ["", "Both match with the corrected eq. 40 (PAPER-NOTES section 4) and b0 = K/T. With eq. 40"
              f" as printed, eq. 38 gives {misprinted[0]:.3f} and {misprinted[1]:.3f} rad/s (numpy).", ""]
    w = np.logspace(-3, 1.5, 600)
    for name, title, key, fixed in (("fig5_observer_bandwidth.png", "Fig. 5: wc = 0.1, wo varies", "wo", 0.1),
                                    ("fig6_control_bandwidth.png", "Fig. 6: wo = 0.1, wc varies", "wc", 0.1)):
        def draw(ax, key=key, fixed=fixed, title=title):
            for x in BANDWIDTHS:
                wc, wo = (fixed, x) if key == "wo" else (x, fixed)
                mag = complementary_sensitivity(w, K_FULL, T_FULL, wc, wo, 0.00065)
                ax.semilogx(w, 20 * np.log10(mag), label=f"{key} = {x:g}")
            ax.axhline(-3, color="k", ls=":", lw=0.8, label="-3 dB")
            ax.set(xlabel="w [rad/s]", ylabel="|L/(1+L)| [dB]", ylim=(-60, 30), title=title + " (eq. 38)")
        figure(out / name, draw)
        lines += [f"![{title}]({name})", ""]


def section_robustness(lines):
    lines += ["## Tables 3 and 4: margins as T and K are scaled (section 4.2)", "",
              "The controller is fixed at wo = 0.3, wc = 0.04, b0 = K/T of the full-load ship"
              " (section 5 rule 2); the FMU analyses L = C Gp (eq. 44) around a ship with T or K"
              " scaled. Gain margins are factors on the loop gain (the loop has a double"
              " integrator, so it is conditionally stable: the gain may neither grow beyond the"
              " upper margin nor fall below the lower one). The last three columns are our"
              " co-simulation of the scaled ship (NomotoShip FMU, custom K and T) with the"
              " autopilot FMU: a 1 rad step in calm water, then 900-1200 s.", "",
              "Two linear loops are analysed. The first columns are the paper's eq. 44 loop, as the paper"
              " writes it: the observer is fed with the controller output u = delta_d and the actuator is"
              " the steering machine lag 1/(T_E s + 1). The three *implemented* columns are the loop the FMU"
              " runs (its `implemented*` calculated parameters): the observer is fed with the measured"
              " rudder and the servo law makes the actuator delta/delta_d = a/(s + a), a = k1 k2 = 1 rad/s"
              " (continuous-time, tanh linearized). Its K range is the factor on the row's K within"
              " which it stays stable (the gain margins of the loop broken at the heading measurement);"
              " its phase margin is read at the rudder demand. The rows 3K and 3.5K are ours, between the"
              " two loops' limits.", "",
              "| ship | stable | largest pole real part 1/s | gain margin (upper) at rad/s | lower gain margin at rad/s"
              " | phase margin deg at rad/s | paper GM | paper PM deg | implemented: stable | implemented: K range"
              " | implemented: phase margin deg at rad/s | overshoot deg | heading error 900-1200 s deg"
              " | rudder peak-to-peak 900-1200 s deg |", "|---" * 14 + "|"]
    b0 = K_FULL / T_FULL
    nominal = autopilot_analysis(shipGain=K_FULL, shipTimeConstant=T_FULL, controlGain=b0, **PAPER_GAINS)
    lines.append(f"| nominal | {margins_row(nominal)} | 37089 | 89.99 | {implemented_row(nominal)}"
                 f" | {scaled_run(K_FULL, T_FULL, b0)} |")
    paper_k = {**PAPER_TABLE4, 3: ("-", "-"), 3.5: ("-", "-")}
    for label, table, scale in (("T", PAPER_TABLE3, (1, 0)), ("K", dict(sorted(paper_k.items())), (0, 1))):
        for f, (gm, pm) in table.items():
            K, T = K_FULL * (f if scale[1] else 1), T_FULL * (f if scale[0] else 1)
            a = autopilot_analysis(shipGain=K, shipTimeConstant=T, controlGain=b0, **PAPER_GAINS)
            lines.append(f"| {f:g}{label} | {margins_row(a)} | {gm} | {pm} | {implemented_row(a)}"
                         f" | {scaled_run(K, T, b0)} |")
    paper_set = autopilot_analysis(shipGain=K_FULL, shipTimeConstant=T_FULL, controlGain=0.00065, **PAPER_GAINS)
    lines += ["", "With the paper's b0 = 0.00065 instead, the nominal loop has gain margins"
              f" {paper_set['lowerGainMargin']:.3f} (lower) and {paper_set['gainMargin']:.3f} (upper) and a"
              f" phase margin of {paper_set['phaseMargin'] / DEG:.1f} deg (implemented loop:"
              f" K from {paper_set['implementedLowerShipGainMargin']:.3f}x to"
              f" {paper_set['implementedShipGainMargin']:.3f}x, phase margin"
              f" {paper_set['implementedPhaseMargin'] / DEG:.1f} deg).", "",
              "### Small signals: the K limit of the loop as implemented", "",
              "The nominal controller on ships of f K, a 0.002 rad setpoint step in calm water (small"
              " enough for the servo law's tanh to stay linear), 1200 s; the largest |heading error|"
              " early and late.", "",
              "| f | paper's loop stable | implemented loop stable | implemented largest pole real part 1/s"
              " | error 300-400 s rad | error 1100-1200 s rad | co-simulation |", "|---" * 7 + "|"]
    disagree = []
    for f in SMALL_SIGNAL_FACTORS:
        a = autopilot_analysis(shipGain=f * K_FULL, shipTimeConstant=T_FULL, controlGain=b0, **PAPER_GAINS)
        early, late = small_step_run(f * K_FULL, T_FULL, b0)
        settles = late < early
        if settles != bool(a["closedLoopStable"]):
            disagree.append(f)
        lines.append(f"| {f:g} | {'yes' if a['closedLoopStable'] else 'no'}"
                     f" | {'yes' if a['implementedClosedLoopStable'] else 'no'}"
                     f" | {a['implementedLargestClosedLoopPoleRealPart']:+.5f} | {early:.2e} | {late:.2e}"
                     f" | {'settles' if settles else 'grows'} |")
    limit_run = scaled_run(3.5 * K_FULL, T_FULL, b0).split(" | ")
    # The same 3.5K ship after steps of 0.05 and 0.1 rad: does it settle?
    medium = {step: small_step_run(3.5 * K_FULL, T_FULL, b0, step) for step in (0.05, 0.1)}
    medium_text = ", ".join(f"{step} rad {'settles' if late < early else 'does not'}"
                            for step, (early, late) in medium.items())
    lines += ["", "**Verdict.** The paper's margins (gain margins of 10^3-10^6, phase margins of 89-90 deg)"
              " do not follow from its eqs. 36, 40 and 44, with or without the misprints. The honest"
              f" nominal loop of those equations has a phase margin of {nominal['phaseMargin'] / DEG:.1f} deg,"
              f" and K (the loop gain) may change only by a factor between {nominal['lowerGainMargin']:.3f}"
              f" and {nominal['gainMargin']:.3f}. So the claim that K and T may each vary 1x..32x with"
              " the loop keeping positive margins is false for the paper's own equations.", "",
              "The loop the FMU runs is not the paper's eq. 44 loop, and it has much larger margins:"
              f" a phase margin of {nominal['implementedPhaseMargin'] / DEG:.1f} deg at"
              f" {nominal['implementedGainCrossoverFrequency']:.3f} rad/s (at the rudder demand, where no"
              " phase crossover limits the gain: a steering gear that moves more or less rudder than"
              " asked is tolerated, since the observer sees the actual rudder), and K may change by a"
              f" factor between {nominal['implementedLowerShipGainMargin']:.3f} and"
              f" {nominal['implementedShipGainMargin']:.3f}. It is still not the paper's 1x..32x: at 4K"
              " and beyond, and at 8T and beyond, it is unstable too, and the co-simulated ships"
              " do not settle (last two columns). A larger T lowers the gain above 1/T and the"
              " phase lead of the ship's pole: 4T is barely damped (see its overshoot). The LESO"
              " estimates the model mismatch as a disturbance, but the estimate lags, and the lag costs"
              " phase.", "",
              "Between the two limits the linear verdicts disagree, and the co-simulation sides with"
              " the implemented loop in small signals: in the table just above, the paper's loop is"
              f" unstable at {', '.join(f'{f:g}' for f in disagree)} K, where the small step settles;"
              " above the implemented limit it grows. In large signals the servo law's rate limit"
              " (k1 = 0.05 rad/s) adds lag: after the 1 rad step the 3.5K ship keeps a limit cycle"
              f" of {limit_run[1]} deg heading error and {limit_run[2]} deg rudder peak-to-peak (its row"
              f" above); a step of {medium_text}. The paper's loop is unstable at 3K too, yet there the"
              " co-simulation settles even after the 1 rad step (its row)."
              " The paper's linear loop is the conservative design model, and autoTune keeps"
              " designing with it.", ""]


def section_auto_tune(lines):
    lines += ["## autoTune for the nine loading conditions (sections 3.2 and 5)", "",
              "The autopilot FMU with `autoTune = true`, `shipGain` and `shipTimeConstant` from Table 5"
              " and the default specification: convergenceTime 200 s (wc = 8/200 = 0.04), wanted"
              " rudder rate 3 deg/s, turnRudderLimit 20 deg for a 1 rad designHeadingChange, waveBandEdge"
              " 0.33 rad/s, minimumGainMargin 2 (both ways), minimumPhaseMargin 25 deg. The closed loop:"
              " the NomotoShip FMU at that loading condition, calm water, 1 rad step, 600 s.", "",
              "The margins are the paper's eq. 44 loop's (the ones autoTune designs with); the two"
              " *implemented* columns are the loop the FMU runs (K range and phase margin as in the"
              " Tables 3 and 4 section).", "",
              "| draft m | K/T | (wc)max eq. 29 | wc | wo | k1 | k2 | bandwidth | gain margin | lower gain margin"
              " | phase margin deg | implemented: K range | implemented: phase margin deg | 98 % at s"
              " | overshoot deg | peak rudder deg |", "|---" * 16 + "|"]
    implemented = []
    for condition, (draft, (K, T)) in enumerate(LOADING.items(), start=1):
        a = autopilot_analysis(autoTune=True, shipGain=K, shipTimeConstant=T)
        r = closed_loop(SHIP, AUTOPILOT, stop_time=600, step=0.1, setpoint=1.0,
                        ship_parameters=dict(loadingCondition=condition),
                        autopilot_parameters=dict(autoTune=True, shipGain=K, shipTimeConstant=T))
        m = turn_metrics(r["time"], np.unwrap(r["heading"]), r["rudderAngle"], 1.0)
        lines.append(
            f"| {draft} | {a['tunedControlGain']:.6f} | {a['maxControlBandwidth']:.4f} | {a['tunedControlBandwidth']:.4f}"
            f" | {a['tunedObserverBandwidth']:.4f} | {a['tunedServoRateLimit']:.4f} | {a['tunedServoGain']:.2f}"
            f" | {a['closedLoopBandwidth']:.4f} | {a['gainMargin']:.3f} | {a['lowerGainMargin']:.3f}"
            f" | {a['phaseMargin'] / DEG:.1f} | {a['implementedLowerShipGainMargin']:.3f} to"
            f" {a['implementedShipGainMargin']:.3f} | {a['implementedPhaseMargin'] / DEG:.1f}"
            f" | {m['time_to_98_percent']:.1f} | {m['overshoot'] / DEG:.2f} | {m['peak_rudder'] / DEG:.1f} |")
        implemented.append(a)
    lines += ["", "In every condition the wave-band constraint is the one that binds: wo stops where the"
              " -3 dB bandwidth reaches 0.33 rad/s (wo about 0.43, a little above the paper's 0.3),"
              " with both gain margins and the phase margin to spare. The turn reaches 98 % close to"
              " the 200 s asked for, without overshoot. The peak rudder is the 35 deg rudderLimit,"
              " not turnRudderLimit: eq. 29 bounds wc, but the first seconds of the turn are driven by"
              " the reference model's feed-forward (wn = 0.03), which eq. 29 does not consider.", "",
              "The loop the FMU runs has more margin than the design model in every condition: phase"
              f" margins of {min(a['implementedPhaseMargin'] for a in implemented) / DEG:.1f}-"
              f"{max(a['implementedPhaseMargin'] for a in implemented) / DEG:.1f} deg (design model:"
              f" {min(a['phaseMargin'] for a in implemented) / DEG:.1f}-"
              f"{max(a['phaseMargin'] for a in implemented) / DEG:.1f}), K up to"
              f" {min(a['implementedShipGainMargin'] for a in implemented):.2f}-"
              f"{max(a['implementedShipGainMargin'] for a in implemented):.2f}x (design model:"
              f" {min(a['gainMargin'] for a in implemented):.2f}-{max(a['gainMargin'] for a in implemented):.2f}x)"
              f" and down to {min(a['implementedLowerShipGainMargin'] for a in implemented):.3f}-"
              f"{max(a['implementedLowerShipGainMargin'] for a in implemented):.3f}x (design model:"
              f" {min(a['lowerGainMargin'] for a in implemented):.3f}-"
              f"{max(a['lowerGainMargin'] for a in implemented):.3f}x).", ""]


def write_report(out):
    out.mkdir(parents=True, exist_ok=True)
    lines = ["# The paper reproduced", "",
             "Li Ronghui, Cao Junhai, Li Tieshan, *Active disturbance rejection control design and"
             " parameters configuration for ship steering with wave disturbance*, Control Theory &"
             " Applications 35(11), 2018: its tables and figures beside ours. Generated by"
             " `tools/paper_report.py` from the NomotoShip and LadrcAutopilot FMUs; do not edit by hand."
             " See [docs/PAPER-NOTES.md](../PAPER-NOTES.md) for the equations and the misprints;"
             " tests/test_analysis.py checks the FMU's analysis against an independent numpy one.", ""]
    section_waves(out, lines)
    section_bandwidth(out, lines)
    section_robustness(lines)
    section_auto_tune(lines)
    lines += ["## Fig. 8: the paper's simulation (section 6.3)", "",
              "Reproduced by `tools/fig8.py`: [docs/fig8.png](../fig8.png), with its figures of merit"
              " in [docs/fig8-metrics.md](../fig8-metrics.md).", ""]
    (out / "REPORT.md").write_text("\n".join(lines))
    return out / "REPORT.md"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "target" / "paper")
    print(write_report(parser.parse_args().out))


if __name__ == "__main__":
    main()
