"""The paper's closed loop (Li, Cao, Li 2018, section 6.3): an autopilot FMU steering a
ship FMU, stepped in Gauss-Seidel order (autopilot, then ship) at a fixed communication
step, with heading -> heading, rudderAngle -> rudderAngle and rudderCommand ->
rudderCommand.

Any autopilot with that connection contract works (inputs headingSetpoint, heading,
rudderAngle; output rudderCommand: LadrcAutopilot, PidAutopilot...), and any ship with
input rudderCommand and outputs heading and rudderAngle (NomotoShip, a foreign hull).

Each step makes the FMUs' own fmi2 calls by value reference, resolved once before the
loop: the ship's fmi2GetReal of every recorded Real (and the two it passes on) writes
straight into a row of a preallocated numpy array, likewise the autopilot's after its
step, plus one fmi2GetBoolean (fmi2GetInteger) per FMU only when Booleans (Integers or
Enumerations) are recorded; the three autopilot inputs go in one fmi2SetReal. So a step
is 6 ctypes calls (7 with the default outputs, whose two Booleans are the autopilot's)
and no name lookup.
"""

from __future__ import annotations

import ctypes

import numpy as np

from .fmu import C_TYPES, Fmu

SHIP_OUTPUTS = ("heading", "yawRate", "rudderAngle", "lowFrequencyHeading", "waveHeading")
AUTOPILOT_OUTPUTS = (
    "rudderCommand",
    "rudderDemand",
    "headingReference",
    "headingReferenceRate",
    "estimatedHeading",
    "estimatedYawRate",
    "estimatedDisturbance",
    "headingError",
    "rudderLimitReached",
    "offHeadingAlarm",
)
# The connection contract.
SHIP_TO_AUTOPILOT = ("heading", "rudderAngle")
AUTOPILOT_INPUTS = ("headingSetpoint",) + SHIP_TO_AUTOPILOT
AUTOPILOT_TO_SHIP = "rudderCommand"


class _Block:
    """Variables of one FMI type of one FMU, read with one fmi2Get* call straight into
    row k of a preallocated (rows x n) numpy array. The function is untyped
    (Fmu.c_function(typed=False)): every argument goes as a ctypes object."""

    def __init__(self, fmu, kind, names, rows):
        ctype, suffix = C_TYPES[kind]
        self.function_name = f"fmi2Get{suffix}"
        self.function = fmu.c_function(self.function_name, typed=False)
        self.names = names
        self.vrs = fmu.value_references(names)
        self.width = len(names)
        self.count = ctypes.c_size_t(self.width)
        self.array = np.zeros((rows, self.width), dtype=np.float64 if ctype is ctypes.c_double else np.int32)
        self.address, self.row_bytes = self.array.ctypes.data, self.array.strides[0]


class _Recorder:
    """The recorded variables of one FMU: a Real block (``first`` names at its start,
    recorded or not: the values the loop passes on) and one block for the Booleans and
    one for the Integers and Enumerations, if any are recorded."""

    def __init__(self, fmu, names, rows, first=()):
        self.fmu = fmu
        self.component = ctypes.c_void_p(fmu.slave.component)
        self.names = list(names)
        by_kind = {"Real": []}
        for name in dict.fromkeys(list(first) + self.names):   # in order, once each
            kind = fmu._vr(name).type   # KeyError naming the FMU when it has no such variable
            if kind not in C_TYPES:
                raise TypeError(f"{fmu.description.modelName}.{name} is a {kind}: closed_loop records "
                                f"Real, Integer, Enumeration and Boolean variables")
            by_kind.setdefault("Integer" if kind == "Enumeration" else kind, []).append(name)
        self.blocks = [_Block(fmu, kind, block, rows) for kind, block in by_kind.items() if block]
        self.reals = self.blocks[0]
        # A ctypes view of the Real rows: indexing it gives a Python float, cheaply.
        self.real_values = (ctypes.c_double * self.reals.array.size).from_buffer(self.reals.array)
        self.others = self.blocks[1:]

    def sample(self, k):
        """Row k of every block (the loop inlines the Real block and calls
        ``sample_others``)."""
        reals = self.reals
        status = reals.function(self.component, reals.vrs, reals.count,
                                ctypes.c_void_p(reals.address + k * reals.row_bytes))
        if status > 1:
            self.fmu.check(status, reals.function_name)
        self.sample_others(k)

    def sample_others(self, k):
        for block in self.others:
            status = block.function(self.component, block.vrs, block.count,
                                    ctypes.c_void_p(block.address + k * block.row_bytes))
            if status > 1:
                self.fmu.check(status, block.function_name)

    def results(self):
        """Each recorded name's column as a contiguous float array (Booleans 0.0 / 1.0)."""
        columns = {}
        for block in self.blocks:
            for j, name in enumerate(block.names):
                columns[name] = np.array(block.array[:, j], dtype=float)
        return {name: columns[name] for name in self.names}


def _present(fmu, names):
    return tuple(n for n in names if fmu.has(n))


def closed_loop(
    ship_fmu,
    autopilot_fmu,
    stop_time=600.0,
    step=0.1,
    setpoint=1.0,
    ship_parameters=None,
    autopilot_parameters=None,
    rudder_override=None,
    ship_outputs=None,
    autopilot_outputs=None,
    connections=None,
):
    """Run the closed loop; returns a dict of numpy arrays, one per output plus
    ``time`` and ``headingSetpoint``, sampled at every communication point (t = 0
    included), and ``log``: the lines both FMUs logged.

    ``ship_outputs`` / ``autopilot_outputs``: the variables to record (Real, Integer,
    Enumeration or Boolean, recorded as floats). By default those of SHIP_OUTPUTS /
    AUTOPILOT_OUTPUTS that the FMU has, so any autopilot with the connection contract
    runs without naming its outputs; a name given explicitly must exist.

    ``setpoint`` is a number [rad] or a function of time. ``rudder_override(t)``, when
    given and not None at t, replaces the autopilot's command to the ship (a jammed or
    hand-steered rudder); the autopilot still sees the actual rudder angle.

    ``connections``: further Real ship outputs passed to autopilot inputs at each
    step, {ship output: autopilot input}, e.g. {"speed": "shipSpeed"}.
    """
    constant_setpoint = not callable(setpoint)
    setpoint_at = (lambda _t, s=setpoint: s) if constant_setpoint else setpoint
    ship = Fmu(str(ship_fmu), instance_name="ship", extract_once=True)
    autopilot = Fmu(str(autopilot_fmu), instance_name="autopilot", extract_once=True)
    try:
        ship.initialize(0.0, **(ship_parameters or {}))
        # The autopilot starts from the ship's initial outputs (bumpless start).
        autopilot.initialize(
            0.0,
            **(autopilot_parameters or {}),
            headingSetpoint=setpoint_at(0.0),
            heading=ship.get("heading"),
            rudderAngle=ship.get("rudderAngle"),
            **{to: ship.get(source) for source, to in (connections or {}).items()},
        )
        passed = tuple(SHIP_TO_AUTOPILOT) + tuple(connections or {})
        autopilot_input_names = AUTOPILOT_INPUTS + tuple((connections or {}).values())
        ship_outputs = _present(ship, SHIP_OUTPUTS) if ship_outputs is None else tuple(ship_outputs)
        autopilot_outputs = (_present(autopilot, AUTOPILOT_OUTPUTS) if autopilot_outputs is None
                             else tuple(autopilot_outputs))
        steps = int(round(stop_time / step))
        ship_record = _Recorder(ship, ship_outputs, steps + 1, first=passed)
        autopilot_record = _Recorder(autopilot, autopilot_outputs, steps + 1, first=(AUTOPILOT_TO_SHIP,))
        setpoints = np.empty(steps + 1)

        # The FMUs' own functions, untyped: every argument a ctypes object made here,
        # except the row addresses and communication points, made per call.
        address, real = ctypes.c_void_p, ctypes.c_double
        sc, ac = ship_record.component, autopilot_record.component
        ship_set = ship.c_function("fmi2SetReal", typed=False)
        ship_do_step = ship.c_function("fmi2DoStep", typed=False)
        autopilot_set = autopilot.c_function("fmi2SetReal", typed=False)
        autopilot_do_step = autopilot.c_function("fmi2DoStep", typed=False)
        h, no_rollback, one = real(step), ctypes.c_int(1), ctypes.c_size_t(1)
        inputs_count = ctypes.c_size_t(len(autopilot_input_names))
        ship_command_vr = ship.value_references([AUTOPILOT_TO_SHIP])
        ship_command = (ctypes.c_double * 1)()
        autopilot_input_vrs = autopilot.value_references(autopilot_input_names)
        autopilot_inputs = (ctypes.c_double * len(autopilot_input_names))()
        # Row k of the Real records: heading and rudderAngle (and the connections) first in the ship's,
        # rudderCommand first in the autopilot's.
        ship_values, ship_width = ship_record.real_values, ship_record.reals.width
        autopilot_values, autopilot_width = autopilot_record.real_values, autopilot_record.reals.width
        ship_get, ship_vrs, ship_count = ship_record.reals.function, ship_record.reals.vrs, ship_record.reals.count
        ship_address, ship_row_bytes = ship_record.reals.address, ship_record.reals.row_bytes
        autopilot_get, autopilot_vrs = autopilot_record.reals.function, autopilot_record.reals.vrs
        autopilot_count = autopilot_record.reals.count
        autopilot_address, autopilot_row_bytes = autopilot_record.reals.address, autopilot_record.reals.row_bytes
        ship_others = ship_record.sample_others if ship_record.others else None
        autopilot_others = autopilot_record.sample_others if autopilot_record.others else None

        # Outputs at t = 0 as initialization computed them.
        ship_record.sample(0)
        autopilot_record.sample(0)
        setpoints[0] = setpoint_at(0.0)
        if constant_setpoint:
            setpoints[1:] = setpoint
            autopilot_inputs[0] = setpoint
        # The communication points passed to fmi2DoStep are summed up, as Fmu.step does.
        t_autopilot, t_ship = autopilot.time, ship.time
        for k in range(steps):
            t = k * step
            # Ship outputs at t -> autopilot inputs.
            if not constant_setpoint:
                autopilot_inputs[0] = setpoint_at(t)
            row = k * ship_width
            autopilot_inputs[1] = ship_values[row]
            autopilot_inputs[2] = ship_values[row + 1]
            for j in range(2, len(passed)):
                autopilot_inputs[j + 1] = ship_values[row + j]
            status = autopilot_set(ac, autopilot_input_vrs, inputs_count, autopilot_inputs)
            if status > 1:
                autopilot.check(status, "fmi2SetReal")
            status = autopilot_do_step(ac, real(t_autopilot), h, no_rollback)
            if status > 1:
                autopilot.check(status, "fmi2DoStep")
            t_autopilot += step
            status = autopilot_get(ac, autopilot_vrs, autopilot_count,
                                   address(autopilot_address + (k + 1) * autopilot_row_bytes))
            if status > 1:
                autopilot.check(status, "fmi2GetReal")
            if autopilot_others is not None:
                autopilot_others(k + 1)
            command = autopilot_values[(k + 1) * autopilot_width]
            if rudder_override is not None:
                override = rudder_override(t)
                if override is not None:
                    command = override
            ship_command[0] = command
            status = ship_set(sc, ship_command_vr, one, ship_command)
            if status > 1:
                ship.check(status, "fmi2SetReal")
            status = ship_do_step(sc, real(t_ship), h, no_rollback)
            if status > 1:
                ship.check(status, "fmi2DoStep")
            t_ship += step
            status = ship_get(sc, ship_vrs, ship_count, address(ship_address + (k + 1) * ship_row_bytes))
            if status > 1:
                ship.check(status, "fmi2GetReal")
            if ship_others is not None:
                ship_others(k + 1)
            if not constant_setpoint:
                setpoints[k + 1] = setpoint_at(t + step)
        autopilot.time, ship.time = t_autopilot, t_ship
        record = {**ship_record.results(), **autopilot_record.results()}
        record["time"] = np.arange(steps + 1) * step
        record["headingSetpoint"] = setpoints
        record["log"] = ship.log + autopilot.log
        return record
    finally:
        ship.close()
        autopilot.close()
