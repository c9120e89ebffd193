"""Four importers nobody here wrote run the heading control system of the system files
build-fmu writes (NomotoShip, two GyroCompass instances gyro1 and gyro2, LadrcAutopilot;
the paper's scenario: calm water, full load, 1 rad step, 600 s), and must agree:

1. FMPy, through the master loop of shipcosim.heading_system.run (Gauss-Seidel: the
   gyros on the ship's present outputs, the autopilot on the gyros' new ones, the ship
   on the new command), given the file's parameter values;
2. fmpy.ssp.simulate_ssp on target/fmu/HeadingControl.ssp (Jacobi), in its own
   process: FMPy's native logger proxy has a single process-wide target (the last
   one registered, here a shipcosim.Fmu long gone), so an FMU message under
   fmpy.ssp in this process would go to a freed callback;
3. OSP libcosim through libcosimpy, from the .ssp and from the OSP folder
   target/fmu/HeadingControl/ (Jacobi), each in its own process: libcosim aborts the
   process on a model error, and it logs (its own messages and the FMUs') to stdout;
4. the Rust `fmi` crate as master (importer-check/tests/rust_fmi_master.rs, run by
   `cargo test`, Gauss-Seidel and Jacobi over the system-files crate's connections),
   whose trajectories are read here; it runs the FMI 3.0 archives of target/fmu/fmi3
   too ("rust-fmi3"), which give the FMI 2.0 trajectories bit for bit.

Every importer runs the step, stop time and parameter values of the system files.
Masters of one algorithm agree to round-off. A Jacobi master hands each FMU the outputs
of the previous communication step, three steps round the loop ship -> gyro ->
autopilot -> ship; at the files' 0.01 s step that moved the heading by 0.014 deg in the
loop without gyros, with them it moves it by up to about 0.2 deg: the gyros quantize the
heading to 0.1 deg, and which sample a quantum step falls on shifts with the delay, which
the autopilot's adaptive wave filter (on by default) answers (with the gyros' resolution
0 the difference is 0.08 deg). So Jacobi and Gauss-Seidel masters are held to
CROSS_ALGORITHM_LIMIT, measured, not to the 0.05 deg of the loop without sensors.
"""

import itertools
import math
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

from conftest import FMU_DIR, ROOT
from shipcosim import heading_system

DEG = math.pi / 180
# Jacobi vs Gauss-Seidel masters (see the module doc): measured 0.17 deg.
CROSS_ALGORITHM_LIMIT = 0.25 * DEG
# Within one master algorithm (fmpy.ssp vs libcosim: only fmpy.ssp's zero start of every
# input for the first step differs).
SAME_ALGORITHM_LIMIT = 0.05 * DEG
SSP = FMU_DIR / "HeadingControl.ssp"
OSP = FMU_DIR / "HeadingControl"
RUST_CSV = ROOT / "target" / "importer-check"
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}

# What libcosim itself says about our FMUs that is its own limitation, not a fault of
# theirs: logged in the test output, tolerated. Anything else at warning level fails.
LIBCOSIM_LIMITATIONS = {
    "FMI 2.0 Enumeration variable type not supported, variable with name loadingCondition will be ignored":
        "libcosim ignores FMI 2.0 Enumeration variables (NomotoShip.loadingCondition); "
        "the system files leave it at its default, the scenario's full load",
    "FMI 2.0 Enumeration variable type not supported, variable with name waveSpectrum will be ignored":
        "libcosim ignores NomotoShip.waveSpectrum; the system files leave it at its default, the linear model",
    "FMI 2.0 Enumeration variable type not supported, variable with name steeringMode will be ignored":
        "libcosim ignores LadrcAutopilot.steeringMode; the system files leave it at its default, normal",
    "FMI 2.0 Enumeration variable type not supported, variable with name headingSource will be ignored":
        "libcosim ignores the autopilots' headingSource output; the alarms, Booleans, are there",
    "FMI 2.0 Enumeration variable type not supported, variable with name turnMode will be ignored":
        "libcosim ignores the autopilots' turnMode; the system files leave it at its default, heading",
    "FMI 2.0 Enumeration variable type not supported, variable with name fault will be ignored":
        "libcosim ignores GyroCompass.fault; the system files leave it at its default, none",
}
# The autopilot's Booleans the libcosim runs record: the two connected status flags
# (start false, so true proves the Boolean connection) and the alarms.
AUTOPILOT_BOOLEANS = ("secondHeadingValid", "rateOfTurnValid", "headingSensorAlarm", "headingMonitorAlarm",
                      "steeringFailureAlarm")

LIBCOSIM_RUN = r"""
import sys
import numpy as np
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimLogging import log_output_level, CosimLogLevel
log_output_level(CosimLogLevel.WARNING)
kind, path, out, steps = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
ex = CosimExecution.from_ssp_file(path) if kind == "ssp" else CosimExecution.from_osp_config_file(path)
observer = CosimObserver.create_last_value()
ex.add_observer(observer)
ship = ex.slave_index_from_instance_name("ship")
autopilot = ex.slave_index_from_instance_name("autopilot")
refs = {v.name.decode(): v.reference for v in ex.slave_variables(ship)}
autopilot_refs = {v.name.decode(): v.reference for v in ex.slave_variables(autopilot)}
flags = [autopilot_refs[name] for name in sys.argv[5].split(",")]
time, heading, booleans = [], [], []
for _ in range(steps):
    assert ex.step(1), "libcosim step failed"
    time.append(ex.status().current_time * 1e-9)
    heading.append(observer.last_real_values(ship, [refs["heading"]])[0])
    booleans.append(observer.last_boolean_values(autopilot, flags))
np.savez(out, time=np.array(time), heading=np.array(heading), booleans=np.array(booleans, dtype=bool))
"""


FMPY_SSP_RUN = r"""
import sys
import numpy as np
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd
from fmpy.ssp.simulation import simulate_ssp
ssp, out, stop, step = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
overrides = dict(a.split("=") for a in sys.argv[5:])
# simulate_ssp ignores the SSD's ParameterBindings and applies only a ParameterSet
# passed in, named '<component>.<variable>' (with the system's name in front it is
# silently not applied): this one holds exactly the SSD's bindings.
ssd = read_ssd(ssp, validate=True)
merged = ParameterSet(name="fromSsd")
for component in ssd.system.elements:
    for binding in component.parameterBindings:
        for parameter_set in binding.parameterValues:
            for p in parameter_set.parameters:
                q = Parameter(name=f"{component.name}.{p.name}")
                q.type, q.value = p.type, overrides.get(f"{component.name}.{p.name}", p.value)
                merged.parameters.append(q)
rows = simulate_ssp(ssp, stop_time=stop, step_size=step, parameter_set=merged)
np.savez(out, time=rows["time"], heading=rows["ship.heading"])
"""


def _run(script, *args, timeout=300):
    """Runs a Python script in a new process; returns (return code, all it printed)."""
    done = subprocess.run([sys.executable, "-c", script, *map(str, args)],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=timeout)
    return done.returncode, done.stdout


def _require(path):
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo run --release -p build-fmu` first")
    return path


@pytest.fixture(scope="module")
def scenario():
    """Step, stop time and parameter values, read from the SSD."""
    with zipfile.ZipFile(_require(SSP)) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    experiment = root.find("ssd:DefaultExperiment", NS)
    algorithm = experiment.find(
        "ssd:Annotations/ssc:Annotation[@type='com.opensimulationplatform']/osp:Algorithm/osp:FixedStepAlgorithm", NS)
    parameters = {}
    convert = {"Real": float, "Integer": int, "Boolean": lambda text: text == "true"}
    for component in root.iterfind("ssd:System/ssd:Elements/ssd:Component", NS):
        values = parameters.setdefault(component.get("name"), {})
        for p in component.iterfind(".//ssv:ParameterSet/ssv:Parameters/ssv:Parameter", NS):
            (value,) = list(p)
            values[p.get("name")] = convert[value.tag.split("}")[1]](value.get("value"))
    step = float(algorithm.get("baseStepSize"))
    stop = float(experiment.get("stopTime"))
    return dict(step=step, stop=stop, steps=int(round(stop / step)), parameters=parameters)


def _run_libcosim(kind, path, tmp_path, steps, booleans=AUTOPILOT_BOOLEANS):
    """LIBCOSIM_RUN in a new process: (return code, all it printed, the .npz it wrote),
    recording the ship's heading and the autopilot's ``booleans``."""
    out = tmp_path / f"libcosim-{kind}.npz"
    return (*_run(LIBCOSIM_RUN, kind, path, out, steps, ",".join(booleans)), out)


def _run_fmpy_ssp(tmp_path, stop, step, *overrides, ssp=SSP):
    """FMPY_SSP_RUN in a new process: (return code, all it printed, the .npz it wrote).
    FMPy's default logger prints '[LEVEL] message' for each FMU message."""
    out = tmp_path / f"fmpy-ssp-{ssp.stem}.npz"
    return (*_run(FMPY_SSP_RUN, ssp, out, stop, step, *overrides), out)


def _libcosim_messages(printed):
    """(from our FMUs, libcosim limitations, other) among the warning/error lines."""
    ours, limitations, other = [], [], []
    for line in printed.splitlines():
        if not any(f"[{level}]" in line for level in ("warning", "error", "fatal")):
            continue
        if "FMI status=" in line:
            ours.append(line)
        elif any(known in line for known in LIBCOSIM_LIMITATIONS):
            limitations.append(line)
        else:
            other.append(line)
    return ours, limitations, other


@pytest.fixture(scope="session")
def gyro_fmu():
    path = FMU_DIR / "GyroCompass.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -p build-fmu` first")
    return path


@pytest.fixture(scope="module")
def runs(scenario, ship_fmu, autopilot_fmu, gyro_fmu, tmp_path_factory):
    """heading trajectories by importer: (times, heading [rad]), what each logged, and
    the libcosim runs' autopilot Booleans."""
    from fmpy import read_model_description

    tmp = tmp_path_factory.mktemp("importers")
    step, stop, steps = scenario["step"], scenario["stop"], scenario["steps"]
    result, logs, notes, booleans = {}, {}, [], {}

    # 1. FMPy, shipcosim.heading_system's master loop, with the file's values only: it
    # wires what the file does (gyro1 heading and rate of turn, gyro2 as second heading;
    # it also passes gyro1's headingValid, which the file leaves at its start, true, and
    # which gyro1 keeps true without a fault), and its gyro defaults are overridden.
    parameters = scenario["parameters"]
    autopilot_parameters = dict(parameters["autopilot"])
    setpoint = autopilot_parameters.pop("headingSetpoint")
    assert set(heading_system.PRIMARY_GYRO) <= set(parameters["gyro1"])
    assert set(heading_system.SECOND_GYRO) <= set(parameters["gyro2"])
    ship_parameters = dict(parameters["ship"])
    # heading_system starts the ship on the setpoint unless told; the file leaves the
    # ship's initialHeading at its start.
    (initial,) = [v for v in read_model_description(str(ship_fmu)).modelVariables if v.name == "initialHeading"]
    ship_parameters.setdefault("initialHeading", float(initial.start))
    run = heading_system.run(ship_fmu, autopilot_fmu, gyro_fmu, stop_time=stop, step=step, setpoint=setpoint,
                             ship=ship_parameters, autopilot=autopilot_parameters, primary=parameters["gyro1"],
                             second=parameters["gyro2"], connect_second=True, rate_from="primary")
    result["FMPy loop"] = (run["time"][1:], run["heading"][1:])
    # heading_system raises on an fmi2 status above Warning and keeps no log; the FMUs'
    # logs under the same inputs are checked in the other importers.
    logs["FMPy loop"] = []
    notes.append("FMPy loop (shipcosim.heading_system): its rows hold the values at the start of each step")

    # 2. fmpy.ssp.
    code, printed, out = _run_fmpy_ssp(tmp, stop, step)
    assert code == 0, f"fmpy.ssp failed ({code}): {printed[-2000:]}"
    rows = np.load(out)
    # Row k holds the values after the step that starts at its 'time' (k h): the results
    # at (k + 1) h. Its time loop adds h up and may take one step past stopTime.
    assert np.allclose(rows["time"][:steps], np.arange(steps) * step, atol=1e-6)
    notes.append("fmpy.ssp: rows are labelled with the start of their step; inputs start at 0.0, "
                 "not at the other FMU's initial outputs; time accumulates by addition "
                 f"({len(rows['time'])} rows for {steps} steps)")
    result["fmpy.ssp"] = ((np.arange(steps) + 1) * step, rows["heading"][:steps])
    logs["fmpy.ssp"] = [l for l in printed.splitlines() if l.strip() and not l.startswith("[OK]")]

    # 3. libcosim, from the .ssp and from the OSP folder.
    for kind, path in (("ssp", SSP), ("osp", _require(OSP))):
        code, printed, out = _run_libcosim(kind, path, tmp, steps)
        name = f"libcosim {kind}"
        ours, limitations, other = _libcosim_messages(printed)
        assert code == 0, f"{name} failed ({code}): {printed[-2000:]}"
        data = np.load(out)
        result[name] = (data["time"], data["heading"])
        booleans[name] = dict(zip(AUTOPILOT_BOOLEANS, data["booleans"].T))
        logs[name] = ours + other
        notes += [f"{name}, importer limitation (tolerated): {why}"
                  for known, why in LIBCOSIM_LIMITATIONS.items() if any(known in line for line in limitations)]

    # 4. rust-fmi, from `cargo test -p importer-check`: the FMI 2.0 archives
    # ("rust-fmi") and the FMI 3.0 ones of target/fmu/fmi3 ("rust-fmi3").
    fmi3 = [ship_fmu.parent / "fmi3" / f.name for f in (ship_fmu, autopilot_fmu, gyro_fmu)]
    for importer, algorithm in itertools.product(("rust-fmi", "rust-fmi3"), ("gauss-seidel", "jacobi")):
        csv = RUST_CSV / f"{importer}-{algorithm}.csv"
        if not csv.is_file():
            pytest.fail(f"{csv} is missing: run `cargo test --release -p importer-check` (tests/run.sh does)")
        sources = (ship_fmu, autopilot_fmu, gyro_fmu, OSP / "OspSystemStructure.xml", *fmi3)
        if csv.stat().st_mtime < max(f.stat().st_mtime for f in sources):
            pytest.fail(f"{csv} is older than the FMUs: rerun `cargo test --release -p importer-check`")
        data = np.loadtxt(csv, delimiter=",", skiprows=1)
        result[f"{importer} {algorithm}"] = (data[1:, 0], data[1:, 1])
        logs[f"{importer} {algorithm}"] = []  # asserted clean by the Rust test itself

    for note in notes:
        print("importer note:", note)
    return dict(result=result, logs=logs, notes=notes, booleans=booleans)


def _common(a, b, step):
    """The two trajectories at their common output times (matched on the step grid)."""
    ka, kb = np.rint(a[0] / step).astype(int), np.rint(b[0] / step).astype(int)
    assert np.allclose(a[0], ka * step, atol=1e-6) and np.allclose(b[0], kb * step, atol=1e-6)
    common, ia, ib = np.intersect1d(ka, kb, return_indices=True)
    return common, a[1][ia], b[1][ib]


def _pairwise(result, step):
    names = list(result)
    table = {}
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            common, ha, hb = _common(result[a], result[b], step)
            # Smallest signed angle: the headings are wrapped to [0, 2 pi).
            d = np.abs((ha - hb + math.pi) % (2 * math.pi) - math.pi)
            table[a, b] = (len(common), float(np.max(d)) / DEG)
    return table


def test_the_ssd_is_valid_ssp_and_fixes_the_step(scenario):
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(str(SSP), validate=True)  # against the SSP 1.0 schema FMPy ships
    assert [e.name for e in ssd.system.elements] == ["ship", "gyro1", "gyro2", "autopilot"]
    assert [e.source for e in ssd.system.elements] == [
        "resources/NomotoShip.fmu", "resources/GyroCompass.fmu", "resources/GyroCompass.fmu", "resources/LadrcAutopilot.fmu"]
    # The wiring heading_system.run(connect_second=True, rate_from="primary") makes,
    # less gyro1.headingValid -> autopilot.headingValid (see
    # test_fmpy_ssp_cannot_take_the_primary_heading_valid_flag).
    assert sorted((c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections) == [
        ("autopilot", "rudderCommand", "ship", "rudderCommand"),
        ("gyro1", "heading", "autopilot", "heading"),
        ("gyro1", "rateOfTurn", "autopilot", "rateOfTurn"),
        ("gyro1", "rateOfTurnValid", "autopilot", "rateOfTurnValid"),
        ("gyro2", "heading", "autopilot", "secondHeading"),
        ("gyro2", "headingValid", "autopilot", "secondHeadingValid"),
        ("ship", "heading", "gyro1", "trueHeading"),
        ("ship", "heading", "gyro2", "trueHeading"),
        ("ship", "rudderAngle", "autopilot", "rudderAngle"),
        ("ship", "yawRate", "gyro1", "yawRate"),
        ("ship", "yawRate", "gyro2", "yawRate"),
    ]
    assert scenario["stop"] == 600 and scenario["step"] == 0.01
    assert scenario["parameters"]["autopilot"]["headingSetpoint"] == 1.0
    gyro1, gyro2 = scenario["parameters"]["gyro1"], scenario["parameters"]["gyro2"]
    assert gyro2["latency"] == 0.5 and gyro1.get("latency", 0.0) == 0.0
    assert gyro1["seed"] != gyro2["seed"] and 0 < gyro1["headingNoise"] < gyro2["headingNoise"]
    with zipfile.ZipFile(SSP) as z:
        assert sorted(z.namelist()) == ["SystemStructure.ssd", "resources/GyroCompass.fmu",
                                        "resources/LadrcAutopilot.fmu", "resources/NomotoShip.fmu"]
        for name in ("NomotoShip", "GyroCompass", "LadrcAutopilot"):
            assert z.read(f"resources/{name}.fmu") == (FMU_DIR / f"{name}.fmu").read_bytes()


def test_the_osp_model_descriptions_fit_the_fmus():
    from fmpy import read_model_description

    ns = {"o": "https://open-simulation-platform.com/OspModelDescription/1.0.0"}
    unit_of_group = {"AngularDisplacement": "rad", "AngularVelocity": "rad/s"}
    for name in ("NomotoShip", "GyroCompass", "LadrcAutopilot"):
        assert (OSP / f"{name}.fmu").read_bytes() == (FMU_DIR / f"{name}.fmu").read_bytes()
        variables = {v.name: v for v in read_model_description(str(OSP / f"{name}.fmu")).modelVariables}
        root = ET.parse(_require(OSP / f"{name}_OspModelDescription.xml")).getroot()
        units = {u.get("name") for u in root.iterfind("o:UnitDefinitions/o:Unit", ns)}
        groups = list(root.find("o:VariableGroups", ns))
        assert len(groups) >= 5, name
        for group in groups:
            kind = group.tag.split("}")[1]
            for v in group.iterfind("o:Variable", ns):
                variable = variables[v.get("ref")]
                assert v.get("unit") == variable.unit == unit_of_group[kind], (name, v.get("ref"))
                assert v.get("unit") in units


ALGORITHM = {"FMPy loop": "gauss-seidel", "rust-fmi gauss-seidel": "gauss-seidel", "fmpy.ssp": "jacobi",
             "libcosim ssp": "jacobi", "libcosim osp": "jacobi", "rust-fmi jacobi": "jacobi",
             "rust-fmi3 gauss-seidel": "gauss-seidel", "rust-fmi3 jacobi": "jacobi"}


def test_all_importers_agree_on_the_heading(runs, scenario):
    """Within SAME_ALGORITHM_LIMIT (0.05 deg) for masters of one algorithm, within
    CROSS_ALGORITHM_LIMIT between Jacobi and Gauss-Seidel (see the module doc)."""
    table = _pairwise(runs["result"], scenario["step"])
    for (a, b), (n, worst) in table.items():
        print(f"{a:>22} vs {b:<22} {n:6d} common times, max |difference| {worst:.5f} deg")
    for (a, b), (n, worst) in table.items():
        assert n >= scenario["steps"] - 1, (a, b, n)
        limit = SAME_ALGORITHM_LIMIT if ALGORITHM[a] == ALGORITHM[b] else CROSS_ALGORITHM_LIMIT
        assert worst < limit / DEG, f"{a} vs {b}: {worst:.4f} deg (limit {limit / DEG} deg)"


def test_importers_of_one_master_algorithm_agree_to_round_off(runs, scenario):
    """Same algorithm, same FMUs, same numbers: FMPy's (shipcosim.heading_system) and
    rust-fmi's Gauss-Seidel loops, and libcosim's two configurations and rust-fmi's
    Jacobi loop; rust-fmi over the FMI 3.0 archives as over the FMI 2.0 ones (bit for
    bit, which importer-check asserts itself)."""
    table = _pairwise(runs["result"], scenario["step"])
    for pair in [("FMPy loop", "rust-fmi gauss-seidel"), ("libcosim ssp", "libcosim osp"),
                 ("libcosim ssp", "rust-fmi jacobi"), ("FMPy loop", "rust-fmi3 gauss-seidel"),
                 ("libcosim ssp", "rust-fmi3 jacobi")]:
        assert table[pair][1] < 1e-9, (pair, table[pair])


def test_each_run_turns_the_ship(runs, scenario):
    """The turn completes in every importer. It overshoots by about 1.5 deg (the loop
    without the gyros: none): the gyros' 0.1 deg resolution, which the autopilot's
    adaptive wave filter answers (resolution 0: no overshoot; waveFilter off: 0.06 deg),
    measured in shipcosim.heading_system and in every importer here alike."""
    for name, (time, heading) in runs["result"].items():
        # heading_system records each step's start: its last row is one step before the end.
        end = 600 - scenario["step"] if name == "FMPy loop" else 600
        assert abs(time[-1] - end) < 1e-6, name
        assert abs(heading[-1] - 1.0) < 0.1 * DEG, (name, heading[-1])
        print(f"{name}: overshoot {(np.max(heading) - 1.0) / DEG:.3f} deg")
        assert np.max(heading) < 1.0 + 2 * DEG, name


def test_libcosim_passes_the_boolean_status_flags_and_no_alarm_is_raised(runs):
    """secondHeadingValid and rateOfTurnValid start false in the autopilot: true all
    run long in libcosim means the Boolean connections (ssc:Boolean connectors in the
    .ssp, VariableConnection in the OSP folder) carry gyro2's and gyro1's flags. The two
    gyros agree within the heading monitor's limit, neither is taken for faulty, and the
    steering gear follows."""
    for name, flags in runs["booleans"].items():
        assert flags["secondHeadingValid"].all() and flags["rateOfTurnValid"].all(), name
        for alarm in ("headingSensorAlarm", "headingMonitorAlarm", "steeringFailureAlarm"):
            assert not flags[alarm].any(), (name, alarm)


def _osp_copy(tmp_path, name, edit):
    folder = tmp_path / name
    folder.mkdir()
    for f in OSP.iterdir():
        (folder / f.name).write_bytes(f.read_bytes())
    config = folder / "OspSystemStructure.xml"
    config.write_text(edit(config.read_text()))
    return folder


def _with_initial_values(text, simulator, values):
    """``text`` (an OspSystemStructure.xml) with Real initial values added to ``simulator``."""
    anchor = f'<Simulator name="{simulator}" source='
    at = text.index("<InitialValues>", text.index(anchor)) + len("<InitialValues>")
    added = "".join(f'\n        <InitialValue variable="{k}"><Real value="{v!r}"/></InitialValue>' for k, v in values.items())
    return text[:at] + added + text[at:]


def test_the_heading_monitor_compares_the_two_gyros_through_libcosim(tmp_path, scenario):
    """The second heading reaches the monitor: in a copy of the OSP folder with gyro2
    5 s late and the monitor's limit at 0.2 deg, the turn (up to ~0.5 deg/s) makes the
    two disagree by more than the limit widened by 2 s of the rate of turn, and
    headingMonitorAlarm rises; in the file as it is, it never does (above)."""
    late = '<InitialValue variable="latency"><Real value="0.5"/></InitialValue>'

    def edit(text):
        assert text.count(late) == 1  # gyro2's
        text = text.replace(late, late.replace("0.5", "5.0"))
        return _with_initial_values(text, "autopilot", {"headingMonitorLimit": 0.2 * DEG})

    folder = _osp_copy(tmp_path, "late-gyro2", edit)
    code, printed, out = _run_libcosim("osp", folder, tmp_path, int(round(300 / scenario["step"])))
    assert code == 0, printed[-2000:]
    flags = dict(zip(AUTOPILOT_BOOLEANS, np.load(out)["booleans"].T))
    assert flags["headingMonitorAlarm"].any()
    assert not flags["headingSensorAlarm"].any()


def test_fmpy_ssp_cannot_take_the_primary_heading_valid_flag(tmp_path, scenario):
    """Why gyro1.headingValid -> autopilot.headingValid is not in the system files: in a
    copy of the .ssp with that connection, libcosim runs as without it (gyro1 stays valid),
    but fmpy.ssp starts every connector at 0.0 and sets it into its input before the
    first step, so for the first 0.01 s the autopilot's primary heading is flagged
    invalid, it loses its heading and re-engages, and the turn lags libcosim's by
    degrees. If this test fails because the two agree, fmpy.ssp gives inputs their
    sources' initial values: connect the flag in system-files/src/system.rs."""
    with zipfile.ZipFile(SSP) as z:
        entries = {n: z.read(n) for n in z.namelist()}
    ssd = entries["SystemStructure.ssd"].decode()
    connector = '<ssd:Connector name="heading" kind="input"><ssc:Real unit="rad"/></ssd:Connector>'
    assert ssd.count(connector) == 1
    ssd = ssd.replace(connector, connector + '\n          <ssd:Connector name="headingValid" kind="input"><ssc:Boolean/></ssd:Connector>')
    flag = '<ssd:Connector name="rateOfTurnValid" kind="output"><ssc:Boolean/></ssd:Connector>'
    at = ssd.index(flag, ssd.index('<ssd:Component name="gyro1"')) + len(flag)
    ssd = ssd[:at] + '\n          <ssd:Connector name="headingValid" kind="output"><ssc:Boolean/></ssd:Connector>' + ssd[at:]
    connection = '<ssd:Connection startElement="gyro1" startConnector="heading" endElement="autopilot" endConnector="heading"/>'
    assert ssd.count(connection) == 1
    ssd = ssd.replace(connection, connection + '\n      <ssd:Connection startElement="gyro1" startConnector="headingValid" '
                                               'endElement="autopilot" endConnector="headingValid"/>')
    entries["SystemStructure.ssd"] = ssd.encode()
    ssp = tmp_path / "WithHeadingValid.ssp"
    with zipfile.ZipFile(ssp, "w") as z:
        for n, data in entries.items():
            z.writestr(n, data)
    from fmpy.ssp.ssd import read_ssd
    read_ssd(str(ssp), validate=True)
    stop = 100.0
    steps = int(round(stop / scenario["step"]))
    code, printed, out = _run_libcosim("ssp", ssp, tmp_path, steps)
    assert code == 0, printed[-2000:]
    with_flag = np.load(out)["heading"]
    code, printed, out = _run_libcosim("ssp", SSP, tmp_path, steps)
    assert code == 0, printed[-2000:]
    assert np.max(np.abs(with_flag - np.load(out)["heading"])) < 1e-12
    code, printed, out = _run_fmpy_ssp(tmp_path, stop, scenario["step"], ssp=ssp)
    assert code == 0, printed[-2000:]
    fmpy_ssp = np.load(out)["heading"][:steps]
    lag = np.max(np.abs(fmpy_ssp - with_flag)) / DEG
    print(f"fmpy.ssp with gyro1.headingValid connected vs libcosim: {lag:.2f} deg in the first {stop:.0f} s")
    assert lag > 1.0


def test_no_importer_reports_an_error_or_warning_from_our_fmus(runs):
    for name, lines in runs["logs"].items():
        assert lines == [], f"{name}: {lines}"


def test_a_bad_value_in_the_system_file_is_reported_through_libcosim(tmp_path, scenario):
    """The log capture of the libcosim runs is not blind: an out-of-range initial value
    in a copy of the OSP configuration reaches its output as our FMU's error."""
    good = '<InitialValue variable="observerBandwidth"><Real value="0.3"/>'

    def edit(text):
        assert good in text
        return text.replace(good, '<InitialValue variable="observerBandwidth"><Real value="-1.0"/>')

    bad = _osp_copy(tmp_path, "bad", edit)
    code, printed, _ = _run_libcosim("osp", bad, tmp_path, 10)
    ours, _, _ = _libcosim_messages(printed)
    assert code != 0
    assert any("observerBandwidth" in line and "status=error" in line for line in ours), printed[-2000:]


def test_a_bad_value_is_reported_through_fmpy_ssp(tmp_path):
    code, printed, _ = _run_fmpy_ssp(tmp_path, 1.0, 0.01, "autopilot.observerBandwidth=-1.0")
    assert code != 0
    assert any(l.startswith("[ERROR]") and "observerBandwidth" in l for l in printed.splitlines()), printed[-2000:]


def test_shipcosim_ssp_gauss_seidel_runs_the_file_as_heading_system_does(scenario, ship_fmu, autopilot_fmu, gyro_fmu):
    """shipcosim.ssp.gauss_seidel, the generic FMPy master over an SSP file that
    test_foreign_hull compares libcosim with, runs HeadingControl.ssp as
    shipcosim.heading_system.run runs its values: to round-off (first 60 s)."""
    from fmpy import read_model_description

    from shipcosim.ssp import gauss_seidel

    stop, step = 60.0, scenario["step"]
    run = gauss_seidel(SSP, ("gyro1", "gyro2", "autopilot", "ship"), stop, step)
    assert run["log"] == []
    parameters = scenario["parameters"]
    autopilot_parameters = dict(parameters["autopilot"])
    setpoint = autopilot_parameters.pop("headingSetpoint")
    (initial,) = [v for v in read_model_description(str(ship_fmu)).modelVariables if v.name == "initialHeading"]
    reference = heading_system.run(ship_fmu, autopilot_fmu, gyro_fmu, stop_time=stop, step=step, setpoint=setpoint,
                                   ship=dict(parameters["ship"], initialHeading=float(initial.start)),
                                   autopilot=autopilot_parameters, primary=parameters["gyro1"],
                                   second=parameters["gyro2"], connect_second=True, rate_from="primary")
    assert np.max(np.abs(run["ship.heading"][:-1] - reference["heading"][1:])) < 1e-12
    assert reference["heading"][-1] > 1 * DEG  # it is turning
