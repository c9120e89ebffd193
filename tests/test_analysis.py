"""The autopilot FMU's frequency analysis (section 4) and autoTune (section 5) against
an independent computation in numpy: the LESO (eq. 14) and control law (eq. 16) as a
state-space controller solved at each frequency (not the transfer-function coefficients
of eq. 40), crossovers found on a dense grid and refined by bisection, closed-loop poles
as eigenvalues of the time-domain loop; and autoTune's closed loops in co-simulation.

Two loops: the paper's eq. 44 loop (observer fed with u, steering lag T_E; `Loop`), and
the loop as implemented (observer fed with the measured rudder, servo law driving the
steering machine; `ImplementedLoop`, the FMU's implemented* values), whose K-stability
limit is also checked by co-simulating the two FMUs."""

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
IMPLEMENTED = ("implementedPhaseMargin", "implementedGainCrossoverFrequency", "implementedGainMargin",
               "implementedGainMarginExists", "implementedLowerGainMargin", "implementedShipGainMargin",
               "implementedLowerShipGainMargin", "implementedClosedLoopStable",
               "implementedLargestClosedLoopPoleRealPart")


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

    def analyse(self):
        result = margins(self.L, max(self.poles().real))
        result["bandwidth"] = crossings(self.L, lambda l: np.abs(l / (1 + l)) - 0.5**0.5)[-1]
        return result


def crossings(L, g):
    """Frequencies where g(L(jw)) changes sign, dense grid + bisection."""
    w = np.logspace(-5, 2, 100001)
    v = np.sign(g(L(w)))
    found = []
    for i in np.nonzero(np.diff(v))[0]:
        lo, hi = w[i], w[i + 1]
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            if np.sign(g(L(mid)))[0] == v[i]:
                lo = mid
            else:
                hi = mid
        found.append(0.5 * (lo + hi))
    return found


SAMPLE_PERIOD = 0.1


def margins(L, pole):
    """Phase margin, gain margins both ways (None: none) of the loop L, by definition."""
    gc = crossings(L, lambda l: np.abs(l) - 1)
    pc = [w for w in crossings(L, lambda l: l.imag) if L(w)[0].real < 0]
    pm = min(((np.angle(L(w)[0]) + math.pi + math.pi) % (2 * math.pi) - math.pi, w) for w in gc)
    factors = [(1 / abs(L(w)[0]), w) for w in pc]
    upper = min((f for f in factors if f[0] > 1), default=None)
    lower = max((f for f in factors if f[0] < 1), default=None)
    # The flags also ask that the continuous figures hold when sampled: the hold and one
    # sample of delay, 1.5 h, lag the phase at the highest gain crossover by less than
    # the phase margin (h = SAMPLE_PERIOD, the default samplePeriod).
    sampled = bool(pole < 0) and 1.5 * SAMPLE_PERIOD * max(gc) < pm[0]
    return dict(stable=pole < 0, sampled=sampled, pole=pole, pm=pm, upper=upper, lower=lower)


class ImplementedLoop:
    """The loop as the autopilot runs it, from the time-domain equations, x = [delta, r,
    phi, z1, z2, z3]: steering machine T_E delta' = delta_r - delta driven by the servo law
    delta_r = T_E (-k1 k2 (delta - delta_d)) + delta (eqs. 30-33, tanh linearized), ship
    T r' = K delta - r, phi' = r, LESO fed with the measured phi and the measured delta,
    delta_d = (-wc^2 z1 - 2 wc z2 - z3)/b0. L_u: broken at delta_d; L_y: broken at the
    heading measurement (the observer's phi), proportional to K."""

    def __init__(self, K, T, wc, wo, b0, k1, k2, TE=2.5):
        l = np.array([3 * wo, 3 * wo**2, wo**3])
        a = np.zeros((6, 6))
        self.b = np.zeros(6)  # delta_d -> x
        self.b[0] = TE * k1 * k2 / TE
        a[0, 0] = ((-TE * k1 * k2 + 1) - 1) / TE
        a[1, 0], a[1, 1], a[2, 1] = K / T, -1 / T, 1
        a[3:, 3] = -l
        a[3, 4] = a[4, 5] = 1
        a[4, 0] = b0
        self.e = np.r_[0, 0, 0, l]  # measured heading -> x
        self.c = np.r_[0, 0, 0, -wc**2, -2 * wc, -1] / b0  # x -> delta_d
        self.a_u = a + np.outer(self.e, np.eye(6)[2])  # heading loop closed
        self.a_y = a + np.outer(self.b, self.c)  # rudder demand loop closed

    @staticmethod
    def _transfer(a, b, c, w):
        w = np.atleast_1d(np.asarray(w, dtype=float))
        x = np.linalg.solve(1j * w[:, None, None] * np.eye(6) - a, np.broadcast_to(b, (len(w), 6))[..., None])
        return -(x[..., 0] @ c)

    def L_u(self, w):
        return self._transfer(self.a_u, self.b, self.c, w)

    def L_y(self, w):
        return self._transfer(self.a_y, self.e, np.eye(6)[2], w)

    def poles(self):
        return np.linalg.eigvals(self.a_u + np.outer(self.b, self.c))

    def analyse(self):
        pole = max(self.poles().real)
        return dict(u=margins(self.L_u, pole), y=margins(self.L_y, pole))


def analysed_by_fmu(autopilot_fmu, **parameters):
    with Fmu(str(autopilot_fmu)) as fmu:
        fmu.initialize(0.0, **parameters)
        return fmu.get_many(ANALYSIS + IMPLEMENTED)


CASES = [  # K, T, wc, wo, b0, T_E
    (*FULL, 0.04, 0.3, 0.00065, 2.5),
    (0.4359, 616.5128, 0.03, 0.15, 0.4359 / 616.5128, 2.5),
    (0.1385, 166.191, 0.02, 1.0, 0.0009, 1.5),
    (4 * FULL[0], FULL[1], 0.04, 0.3, FULL[0] / FULL[1], 2.5),  # unstable
    (*FULL, 0.1, 10.0, FULL[0] / FULL[1], 2.5),
]
IMPLEMENTED_CASES = [  # K, T, wc, wo, b0, k1, k2, T_E
    (*FULL, 0.04, 0.3, FULL[0] / FULL[1], 0.05, 20.0, 2.5),
    (*FULL, 0.04, 0.3, 0.00065, 0.05, 20.0, 4.0),
    (0.4359, 616.5128, 0.03, 0.15, 0.4359 / 616.5128, 0.1, 5.0, 2.5),
    (0.1385, 166.191, 0.02, 1.0, 0.0009, 0.02, 20.0, 1.5),
    (3.5 * FULL[0], FULL[1], 0.04, 0.3, FULL[0] / FULL[1], 0.05, 20.0, 2.5),  # the paper's loop: unstable
    (4 * FULL[0], FULL[1], 0.04, 0.3, FULL[0] / FULL[1], 0.05, 20.0, 2.5),  # unstable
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
    assert bool(fmu["closedLoopStable"]) == ours["sampled"]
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


@pytest.mark.parametrize("K, T, wc, wo, b0, k1, k2, TE", IMPLEMENTED_CASES)
def test_implemented_loop_parameters_match_an_independent_state_space(autopilot_fmu, K, T, wc, wo, b0, k1, k2,
                                                                        TE):
    fmu = analysed_by_fmu(autopilot_fmu, shipGain=K, shipTimeConstant=T, controlBandwidth=wc,
                          observerBandwidth=wo, controlGain=b0, servoRateLimit=k1, servoGain=k2,
                          steeringTimeConstant=TE)
    ours = ImplementedLoop(K, T, wc, wo, b0, k1, k2, TE).analyse()
    u, y = ours["u"], ours["y"]
    close = lambda a, b: a == pytest.approx(b, rel=1e-7, abs=1e-12)
    assert bool(fmu["implementedClosedLoopStable"]) == (u["sampled"] and y["sampled"])
    assert close(fmu["implementedLargestClosedLoopPoleRealPart"], u["pole"])
    assert close(fmu["implementedPhaseMargin"], u["pm"][0])
    assert close(fmu["implementedGainCrossoverFrequency"], u["pm"][1])
    none = lambda m: 0.0 if m is None or not u["stable"] else m[0]
    assert bool(fmu["implementedGainMarginExists"]) == (u["stable"] and u["upper"] is not None)
    assert close(fmu["implementedGainMargin"], none(u["upper"]))
    assert close(fmu["implementedLowerGainMargin"], none(u["lower"]))
    assert close(fmu["implementedShipGainMargin"], none(y["upper"]))
    assert close(fmu["implementedLowerShipGainMargin"], none(y["lower"]))
    if u["stable"]:  # the K range by its meaning: the poles of the scaled ship's loop
        for factor, stable in ((0.999, True), (1.001, False)):
            scaled = ImplementedLoop(K * factor * y["upper"][0], T, wc, wo, b0, k1, k2, TE)
            assert (max(scaled.poles().real) < 0) == stable
    # The paper's analysis is unchanged by all this.
    paper = Loop(K, T, wc, wo, b0, TE).analyse()
    assert bool(fmu["closedLoopStable"]) == paper["sampled"] and close(fmu["phaseMargin"], paper["pm"][0])


def small_step_error(ship_fmu, autopilot_fmu, factor):
    """Heading error of a 0.002 rad setpoint step, calm sea, the paper's gains with
    b0 = K/T of the full-load ship, on a ship with factor K: the largest |error| over
    200-300 s and over 500-600 s."""
    K, T = FULL
    r = closed_loop(ship_fmu, autopilot_fmu, stop_time=600, step=0.1, setpoint=0.002,
                    ship_parameters=dict(loadingCondition=0, nomotoGain=factor * K, nomotoTimeConstant=T),
                    autopilot_parameters=dict(observerBandwidth=0.3, controlBandwidth=0.04, servoRateLimit=0.05,
                                              servoGain=20.0, controlGain=K / T),
                    ship_outputs=("heading",), autopilot_outputs=("rudderCommand",))
    error, t = np.abs(np.unwrap(r["heading"]) - 0.002), r["time"]
    return error[(t >= 200) & (t < 300)].max(), error[t >= 500].max()


def test_co_simulation_keeps_the_implemented_k_limit_not_the_papers(ship_fmu, autopilot_fmu):
    K, T = FULL
    fmu = analysed_by_fmu(autopilot_fmu, shipGain=K, shipTimeConstant=T, controlGain=K / T)
    limit = fmu["implementedShipGainMargin"]
    assert fmu["gainMargin"] < 3.0 < 3.5 < limit < 3.8, (fmu["gainMargin"], limit)
    # 3.5 K: beyond the paper's limit, inside the implemented one: the step settles.
    early, late = small_step_error(ship_fmu, autopilot_fmu, 3.5)
    assert late < 0.05 * early and late < 2e-5, (early, late)
    # 3.8 K: beyond the implemented limit: the oscillation grows.
    early, late = small_step_error(ship_fmu, autopilot_fmu, 3.8)
    assert late > 1.5 * early and late > 1e-4, (early, late)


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


@pytest.mark.parametrize("sample_period", [30.0, 60.0])
def test_long_sample_periods_are_not_reported_stable(autopilot_fmu, sample_period):
    """Issue 12: at 30 or 60 s the continuous figures do not describe the sampled loop
    (which swings by up to 167 deg); the flags say so, the margins stay continuous."""
    fmu = analysed_by_fmu(autopilot_fmu, samplePeriod=sample_period)
    short = analysed_by_fmu(autopilot_fmu, samplePeriod=0.1)
    assert short["closedLoopStable"] and short["implementedClosedLoopStable"]
    assert not fmu["closedLoopStable"] and not fmu["implementedClosedLoopStable"]
    assert fmu["phaseMargin"] == short["phaseMargin"]
