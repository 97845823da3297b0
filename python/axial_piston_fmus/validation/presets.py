"""The two validation setups and the channels their measured-data files carry.

A preset names the channels of a test file (name, quantity, whether it is
required), how each feeds the FMUs, which channel is the target and which
sensor measured it. Channel names are what the CSV header must use.

``pvplus``  PVplus 360 in control mode ``measured_pressure``: inputs shaft
            speed, compensator (setting chamber A) pressure and high pressure
            (port B, the pump outlet); target the LVDT on the setting piston
            (FMU output ``setting_piston_A.position``, travel from the max-angle
            position).
``c24_d1fb`` C24-195 with the D1FB proportional valve (control mode
            ``valve``): inputs solenoid current (normalised to the nominal
            current = valve ``command``), shaft speed, high pressure (port A by
            default: the C24 motors at +40 deg with A high and pumps below
            zero with A high); target the yoke angle sensor (``swivel_angle``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..units import BAR
from .sensors import Sensor


@dataclass(frozen=True)
class Channel:
    name: str
    quantity: str  # key of units.QUANTITIES
    role: str  # "input" or "target"
    required: bool
    description: str
    plausible: tuple[float, float]  # SI range; values outside it mean a wrong unit or a broken sensor
    default: float | None = None  # SI value when an optional input channel is absent


@dataclass(frozen=True)
class Preset:
    name: str
    title: str
    fmu: str  # FMU file name in FMU_DIR
    channels: tuple[Channel, ...]
    target: str  # channel name of the target
    target_output: str  # FMU output the target sensor measures
    sensor: Sensor  # default target sensor (file metadata overrides)
    step_channel: str  # the input whose steps define the test's steps
    high_pressure_port: str  # default port of the 'p_high' channel (file metadata 'high_pressure_port' overrides)
    start_values: dict[str, float] = field(default_factory=dict)
    controller_fmu: str | None = None

    def channel(self, name: str) -> Channel:
        for c in self.channels:
            if c.name == name:
                return c
        raise KeyError(name)

    @property
    def required(self) -> list[str]:
        return [c.name for c in self.channels if c.required]


_PRESSURE = (0.0, 1000 * BAR)

PVPLUS = Preset(
    name="pvplus",
    title="PVplus 360, setting chamber pressure measured (control mode measured_pressure)",
    fmu="PVplus_360.fmu",
    channels=(
        Channel("shaft_speed", "speed", "input", True, "shaft speed", (-1200.0, 1200.0)),
        Channel(
            "p_control", "pressure", "input", True, "compensator (setting chamber A) pressure, absolute", _PRESSURE
        ),
        Channel("p_high", "pressure", "input", True, "high (system) pressure at the pump outlet", _PRESSURE),
        Channel("p_low", "pressure", "input", False, "low (inlet) pressure", _PRESSURE, default=1 * BAR),
        Channel("p_case", "pressure", "input", False, "case drain pressure", _PRESSURE, default=1 * BAR),
        Channel(
            "lvdt",
            "length",
            "target",
            True,
            "LVDT on the setting piston: travel from the max-angle position",
            (-0.5, 0.5),
        ),
    ),
    target="lvdt",
    target_output="setting_piston_A.position",
    sensor=Sensor(kind="lvdt", gain=1.0, offset=0.0, delay=0.0, time_constant=0.0),
    step_channel="p_control",
    high_pressure_port="B",
    # the thesis's setup: no seal friction on the setting piston; its viscous
    # part (the library's 2000 N.s/m, set by the seal-damping rule of
    # docs/machines.md) is lumped into the tuned friction.viscous
    start_values={"module.control_mode": 1, "setting_piston_A.seal_viscous": 0.0},
)

C24_D1FB = Preset(
    name="c24_d1fb",
    title="C24-195 with the D1FB proportional valve (control mode valve)",
    fmu="C24_195.fmu",
    channels=(
        Channel(
            "solenoid_current",
            "command",
            "input",
            True,
            "solenoid current (A, mA: divided by the file's nominal_current) or the command as a fraction (1, %)",
            (-1.5, 1.5),
        ),
        Channel("shaft_speed", "speed", "input", True, "shaft speed", (-1200.0, 1200.0)),
        Channel(
            "p_high",
            "pressure",
            "input",
            True,
            "high pressure (port given by high_pressure_port, default A)",
            _PRESSURE,
        ),
        Channel("p_low", "pressure", "input", False, "low (boost) pressure", _PRESSURE, default=1 * BAR),
        Channel(
            "p_supply", "pressure", "input", False, "valve supply pressure P (default: the high pressure)", _PRESSURE
        ),
        Channel("p_tank", "pressure", "input", False, "valve tank pressure T", _PRESSURE, default=1 * BAR),
        Channel("p_case", "pressure", "input", False, "case drain pressure", _PRESSURE, default=1 * BAR),
        Channel("yoke_angle", "angle", "target", True, "angle sensor on the yoke", (-1.6, 1.6)),
    ),
    target="yoke_angle",
    target_output="swivel_angle",
    sensor=Sensor(kind="angle", gain=1.0, offset=0.0, delay=0.0, time_constant=0.0),
    step_channel="solenoid_current",
    high_pressure_port="A",
    start_values={"module.control_mode": 2},
    controller_fmu="D1FB.fmu",
)

PRESETS: dict[str, Preset] = {p.name: p for p in (PVPLUS, C24_D1FB)}


def get_preset(name: str) -> Preset:
    try:
        return PRESETS[name]
    except KeyError:
        raise KeyError(f"unknown preset '{name}'; presets: {', '.join(PRESETS)}") from None
