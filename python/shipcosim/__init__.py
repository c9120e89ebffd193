"""Load and co-simulate the NomotoShip and LadrcAutopilot FMUs with FMPy.

    from shipcosim import Fmu, closed_loop
    result = closed_loop("target/fmu/NomotoShip.fmu", "target/fmu/LadrcAutopilot.fmu",
                         stop_time=600, step=0.1, setpoint=1.0)
    result["heading"], result["rudderAngle"], result["time"]
"""

from .fmu import Fmu, FmuError
from .closed_loop import closed_loop

__all__ = ["Fmu", "FmuError", "closed_loop"]
