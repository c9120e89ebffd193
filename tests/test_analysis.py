"""The autopilot FMU's frequency analysis (section 4) and autoTune (section 5) against
an independent computation in numpy: the LESO (eq. 14) and control law (eq. 16) as a
state-space controller solved at each frequency (not the transfer-function coefficients
of eq. 40), crossovers found on a dense grid and refined by bisection, closed-loop poles
as eigenvalues of the time-domain loop; and autoTune's closed loops in co-simulation."""

import math

import numpy as np
import pytest

from shipcosim import Fmu, FmuError, closed_loop
from shipcosim.metrics import turn_metrics

DEG = math.pi / 180
FULL = (0.0702, 141.6738)
LOADING = [(0.1385, 166.191), (0.1663, 202.6424), (0.412, 525.1182), (0.4359, 616.5128),
           (0.2285, 343.1596), (0.1567, 248.712), (0.1258, 215.5702), (0.1033, 185.6271), FULL]
ANALYSIS = ("closedLoopBandwidth", "gainMargin", "gainMarginExists", "phaseCrossoverFrequency",
            "lowerGainMargin", "lowerPhaseCrossoverFrequency", "phaseMargin", "gainCrossoverFrequency",
            "closedLoopStable", "largestClosedLoopPoleRealPart", "maxControlBandwidth",
            "tunedObserverBandwidth", "tunedControlBandwidth", "tunedControlGain",
            "tunedServoRateLimit", "tunedServoGain")


class Loop:
    """The loop of section 4 from the time-domain equations: plant T_E delta' = u - delta,
    T r' = K delta - r, phi' = r; LESO fed with u; u = (-wc^2 z1 - 2 wc z2 - z3)/b0."""

    def __init__(self, K, T, wc, wo, b0, TE=2.5):
        self.K, self.T, self.TE, self.b0 = K, T, TE, b0
        self.l = np.array([3 * wo, 3 * wo**2, wo**3])
        self.f = np.array([-wc**2, -2 * wc, -1.0]) / b0
        a = np.array([[0.0, 1, 0], [0, 0, 1], [0, 0, 0]]) - np.outer(self.l, [1, 0, 0])
        a[1] += b0 * self.f
        self.a = a

    def L(self, w):
        """Open loop C(jw) Gp(jw) for an array of w, C = -u/phi by linear solves."""
        w = np.atleast_1d(np.asarray(w, dtype=float))
        m = 1j * w[:, None, None] * np.eye(3) - self.a
        z = np.linalg.solve(m, np.broadcast_to(self.l, (len(w), 3))[..., None])[..., 0]
        c = -(z @ self.f)
        s = 1j * w
        return c * self.K / ((self.TE * s + 1) * (self.T * s + 1) * s)

    def poles(self):
        a = np.zeros((6, 6))  # x = [delta, r, phi, z1, z2, z3]
        a[0, 3:] = self.f / self.TE
        a[0, 0] = -1 / self.TE
        a[1, 0], a[1, 1], a[2, 1] = self.K / self.T, -1 / self.T, 1
        a[3:, 3:] = self.a
        a[3:, 2] = self.l
        return np.linalg.eigvals(a)

    def crossings(self, g):
        """Frequencies where g(L(jw)) changes sign, dense grid + bisection."""
        w = np.logspace(-5, 2, 100001)
        v = np.sign(g(self.L(w)))
        found = []
        for i in np.nonzero(np.diff(v))[0]:
            lo, hi = w[i], w[i + 1]
            for _ in range(80):
                mid = 0.5 * (lo + hi)
                if np.sign(g(self.L(mid)))[0] == v[i]:
                    lo = mid
                else:
                    hi = mid
            found.append(0.5 * (lo + hi))
        return found

    def analyse(self):
        pole = max(self.poles().real)
        gc = self.crossings(lambda l: np.abs(l) - 1)
        pc = [w for w in self.crossings(lambda l: l.imag) if self.L(w)[0].real < 0]
        bw = self.crossings(lambda l: np.abs(l / (1 + l)) - 0.5**0.5)[-1]
        pm = min(((np.angle(self.L(w)[0]) + math.pi + math.pi) % (2 * math.pi) - math.pi, w) for w in gc)
        factors = [(1 / abs(self.L(w)[0]), w) for w in pc]
        upper = min((f for f in factors if f[0] > 1), default=None)
        lower = max((f for f in factors if f[0] < 1), default=None)
        return dict(bandwidth=bw, stable=pole < 0, pole=pole, pm=pm, upper=upper, lower=lower)


def analysed_by_fmu(autopilot_fmu, **parameters):
    with Fmu(str(autopilot_fmu)) as fmu:
        fmu.initialize(0.0, **parameters)
        return fmu.get_many(ANALYSIS)


CASES = [  # K, T, wc, wo, b0, T_E
    (*FULL, 0.04, 0.3, 0.00065, 2.5),
    (0.4359, 616.5128, 0.03, 0.15, 0.4359 / 616.5128, 2.5),
    (0.1385, 166.191, 0.02, 1.0, 0.0009, 1.5),
    (4 * FULL[0], FULL[1], 0.04, 0.3, FULL[0] / FULL[1], 2.5),  # unstable
    (*FULL, 0.1, 10.0, FULL[0] / FULL[1], 2.5),
]


@pytest.mark.parametrize("K, T, wc, wo, b0, TE", CASES)
@pytest.mark.parametrize("direction", [1, -1])
def test_calculated_parameters_match_an_independent_frequency_response(autopilot_fmu, K, T, wc, wo, b0, TE,
                                                                       direction):
    # rudderDirection -1 with the mirrored hull (K < 0) is the same loop.
    fmu = analysed_by_fmu(autopilot_fmu, shipGain=direction * K, shipTimeConstant=T, rudderDirection=direction,
                          controlBandwidth=wc, observerBandwidth=wo, controlGain=b0, steeringTimeConstant=TE)
    ours = Loop(K, T, wc, wo, b0, TE).analyse()
    close = lambda a, b: a == pytest.approx(b, rel=1e-7, abs=1e-12)
    assert close(fmu["closedLoopBandwidth"], ours["bandwidth"])
    assert bool(fmu["closedLoopStable"]) == ours["stable"]
    assert close(fmu["largestClosedLoopPoleRealPart"], ours["pole"])
    assert close(fmu["phaseMargin"], ours["pm"][0]) and close(fmu["gainCrossoverFrequency"], ours["pm"][1])
    if ours["stable"]:
        assert fmu["gainMarginExists"] and close(fmu["gainMargin"], ours["upper"][0])
        assert close(fmu["phaseCrossoverFrequency"], ours["upper"][1])
        assert close(fmu["lowerGainMargin"], ours["lower"][0])
        assert close(fmu["lowerPhaseCrossoverFrequency"], ours["lower"][1])
    else:
        assert not fmu["gainMarginExists"]
        assert fmu["gainMargin"] == fmu["lowerGainMargin"] == fmu["phaseCrossoverFrequency"] == 0
    assert close(fmu["maxControlBandwidth"], 2 * K * 20 * DEG / 1.0)


@pytest.mark.parametrize("wc, paper", [(0.04, 0.267), (0.08, 0.313)])
def test_section_4_1_minus_3_db_figures_within_one_percent(autopilot_fmu, wc, paper):
    K, T = FULL
    fmu = analysed_by_fmu(autopilot_fmu, shipGain=K, shipTimeConstant=T, observerBandwidth=0.3,
                          controlBandwidth=wc, controlGain=K / T)
    assert fmu["closedLoopBandwidth"] == pytest.approx(paper, rel=0.01)


def failed_constraints(a):
    return [name for name, ok in (("stable", a["stable"]), ("band", a["bandwidth"] < 0.33),
                                  ("gain", a["upper"] is None or a["upper"][0] >= 2),
                                  ("lower", a["lower"] is None or a["lower"][0] <= 0.5),
                                  ("phase", a["pm"][0] >= 25 * DEG)) if not ok]


@pytest.fixture(scope="module")
def tuned(autopilot_fmu):
    return [analysed_by_fmu(autopilot_fmu, autoTune=True, shipGain=K, shipTimeConstant=T) for K, T in LOADING]


def test_auto_tune_choices_keep_every_constraint_they_claim(tuned):
    for (K, T), v in zip(LOADING, tuned):
        k1 = 3 * DEG  # the default wantedRudderRate
        assert v["tunedControlGain"] == pytest.approx(K / T, rel=1e-12)
        assert v["tunedServoRateLimit"] == pytest.approx(k1) and v["tunedServoGain"] == pytest.approx(1 / k1)
        wc_max = 2 * K * 20 * DEG / 1.0  # eq. 29, turnRudderLimit 20 deg, 1 rad
        assert v["tunedControlBandwidth"] == pytest.approx(min(8 / 200, wc_max), rel=1e-12)
        wc, wo = v["tunedControlBandwidth"], v["tunedObserverBandwidth"]
        assert wo >= wc
        chosen = Loop(K, T, wc, wo, K / T).analyse()
        assert failed_constraints(chosen) == [], (K, T, chosen)
        # The largest wo that keeps them: a little more breaks one (here: the wave band).
        assert failed_constraints(Loop(K, T, wc, wo * 1.001, K / T).analyse()) != []
        assert v["closedLoopBandwidth"] == pytest.approx(chosen["bandwidth"], rel=1e-7)


def test_auto_tune_turns_the_nine_loading_conditions_without_overshoot(ship_fmu, autopilot_fmu):
    for condition, (K, T) in enumerate(LOADING, start=1):
        run = closed_loop(ship_fmu, autopilot_fmu, stop_time=600, step=0.1, setpoint=1.0,
                          ship_parameters=dict(loadingCondition=condition),
                          autopilot_parameters=dict(autoTune=True, shipGain=K, shipTimeConstant=T))
        assert [l for l in run["log"] if l.status != "OK"] == []
        m = turn_metrics(run["time"], np.unwrap(run["heading"]), run["rudderAngle"], 1.0)
        assert m["overshoot"] <= 1 * DEG, (condition, m)
        assert m["time_to_98_percent"] <= 1.25 * 200, (condition, m)


def test_an_impossible_auto_tune_fails_initialization_with_the_constraint(autopilot_fmu):
    fmu = Fmu(str(autopilot_fmu))
    try:
        with pytest.raises(FmuError):
            fmu.initialize(0.0, autoTune=True, minimumPhaseMargin=60 * DEG)
        errors = [l.message for l in fmu.log if l.status == "Error"]
        assert any("autoTune" in e and "minimumPhaseMargin" in e for e in errors), errors
    finally:
        fmu.close()
