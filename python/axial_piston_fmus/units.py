"""Units: SI factors of the display units, and the units of measured channels.

The FMUs speak SI (Pa, m3/s, rad, rad/s); scripts multiply by these factors to
enter display values and divide to show them: ``200 * BAR`` is 200 bar in Pa,
``q / LPM`` is a flow in L/min.

For measured data, every quantity lists the units a measured-data file may write; a value ``v``
in unit ``u`` is ``v * factor + offset`` in SI. A pressure unit names its
reference: ``bar(a)`` absolute, ``bar(g)`` gauge (the standard atmosphere is
added, so the FMU receives absolute pressures as its interface requires); the
same for ``Pa``, ``kPa``, ``MPa``. A bare ``bar`` is refused by
``unit_problem`` with the choice explained: rig transducers mostly read gauge,
and taking their reading as absolute is a steady 1 bar error. ``psi`` is not
taken (neither does ``fmu-export``): the message gives the conversion.
"""

from __future__ import annotations

import math
from typing import Any

P_ATM = 101325.0  # Pa, standard atmosphere (gauge -> absolute)
BAR = 1e5  # Pa per bar
LPM = 1 / 6e4  # m3/s per L/min
DEG = math.pi / 180  # rad per degree
RPM = 2 * math.pi / 60  # rad/s per rev/min
CM3 = 1e-6  # m3 per cm3
MM = 1e-3  # m per mm

# quantity -> SI unit, {unit: (factor, offset)}
QUANTITIES: dict[str, tuple[str, dict[str, tuple[float, float]]]] = {
    "time": ("s", {"s": (1.0, 0.0), "ms": (1e-3, 0.0)}),
    # every pressure names its reference: (a) absolute, (g) gauge (P_ATM added);
    # a bare 'bar' is refused (see UNQUALIFIED_PRESSURE), psi is not taken
    "pressure": (
        "Pa(a)",
        {
            "Pa(a)": (1.0, 0.0),
            "kPa(a)": (1e3, 0.0),
            "bar(a)": (1e5, 0.0),
            "MPa(a)": (1e6, 0.0),
            "Pa(g)": (1.0, P_ATM),
            "kPa(g)": (1e3, P_ATM),
            "bar(g)": (1e5, P_ATM),
            "MPa(g)": (1e6, P_ATM),
        },
    ),
    "speed": (
        "rad/s",
        {
            "rad/s": (1.0, 0.0),
            "rpm": (2 * math.pi / 60, 0.0),
            "1/min": (2 * math.pi / 60, 0.0),
            "rev/s": (2 * math.pi, 0.0),
        },
    ),
    "length": ("m", {"m": (1.0, 0.0), "mm": (1e-3, 0.0), "um": (1e-6, 0.0)}),
    "angle": ("rad", {"rad": (1.0, 0.0), "deg": (math.pi / 180, 0.0)}),
    "current": ("A", {"A": (1.0, 0.0), "mA": (1e-3, 0.0)}),
    # a command normalised to its nominal value, or a current (normalised with
    # the file's 'nominal_current')
    "command": ("1", {"1": (1.0, 0.0), "%": (1e-2, 0.0), "A": (1.0, 0.0), "mA": (1e-3, 0.0)}),
    "voltage": ("V", {"V": (1.0, 0.0), "mV": (1e-3, 0.0)}),
    "fraction": ("1", {"1": (1.0, 0.0), "%": (1e-2, 0.0)}),
}


UNQUALIFIED_PRESSURE = ("Pa", "kPa", "bar", "MPa")
PSI = 6894.757293168  # Pa per psi


def unit_problem(unit: str, quantity: str) -> str | None:
    """Why ``unit`` is not allowed for ``quantity`` (None when it is): names the allowed units,
    and for a pressure without its reference or in psi explains the choice and the fix."""
    if unit in QUANTITIES[quantity][1]:
        return None
    if quantity == "pressure":
        bare = unit.strip()
        if bare in UNQUALIFIED_PRESSURE:
            return (
                f"unit '{unit}' does not say whether the pressure is gauge or absolute. Rig pressure "
                f"transducers almost always read gauge (relative to the atmosphere) and the FMUs take "
                f"absolute pressures, so the choice shifts every value by 1.013 bar: write '{bare}(g)' for "
                f"a gauge reading (101325 Pa are added) or '{bare}(a)' for an absolute one"
            )
        low = bare.lower()
        if low.startswith("psi"):
            return (
                f"unit '{unit}' is not accepted (fmu-export does not take psi either): convert the column "
                f"to bar (1 psi = {PSI / 1e5:.6g} bar) and write 'bar(g)' for a gauge reading or 'bar(a)' "
                f"for an absolute one"
            )
        for base in UNQUALIFIED_PRESSURE:
            if low in (base.lower() + "g", base.lower() + "a", base.lower() + "(abs)", base.lower() + " g"):
                ref = "a" if "a" in low[len(base) :] else "g"
                return f"unit '{unit}' not allowed for a pressure; write '{base}({ref})'"
    return f"unit '{unit}' not allowed for a {quantity}; allowed: {', '.join(allowed_units(quantity))}"


def allowed_units(quantity: str) -> list[str]:
    """The units a channel of this quantity may be written in."""
    return list(QUANTITIES[quantity][1])


def si_unit(quantity: str) -> str:
    return QUANTITIES[quantity][0]


def to_si(values: Any, quantity: str, unit: str) -> Any:
    """``values`` (float or numpy array) in ``unit`` -> SI. KeyError if not allowed."""
    factor, offset = QUANTITIES[quantity][1][unit]
    return values * factor + offset


def from_si(values: Any, quantity: str, unit: str) -> Any:
    factor, offset = QUANTITIES[quantity][1][unit]
    return (values - offset) / factor


def parse_quantity_value(text: str, quantity: str) -> float:
    """'2 ms', '0.8A', '1.5' (SI) -> SI float. ValueError with the allowed units."""
    t = text.strip()
    units = sorted(QUANTITIES[quantity][1], key=len, reverse=True)
    for u in units:
        if t.endswith(u):
            head = t[: -len(u)].strip()
            try:
                return float(to_si(float(head), quantity, u))
            except ValueError:
                break
    try:
        return float(t)
    except ValueError:
        raise ValueError(
            f"'{text}' is not a number with a {quantity} unit "
            f"(allowed: {', '.join(allowed_units(quantity))}; no unit = {si_unit(quantity)})"
        ) from None
