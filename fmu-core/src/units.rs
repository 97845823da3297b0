//! Units: every variable is SI inside; display units are declared for the
//! importer (bar, deg, mm, rpm, L/min, ...). The same table converts parameter
//! values given in the machine files (`{"value": 120, "unit": "mm"}`) to SI.

/// A display unit: `value_in_display = factor * value_in_si + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// An SI unit with its base-unit exponents and display units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub base: [i32; 8],
    pub displays: &'static [DisplayUnit],
    /// The display unit the FMU proposes by default, if any.
    pub default_display: Option<&'static str>,
}

const fn du(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit {
        name,
        factor,
        offset: 0.0,
    }
}

const DEG: f64 = 57.295_779_513_082_32;

//                                        kg m  s  A  K mol cd rad
pub static UNITS: &[Unit] = &[
    Unit {
        name: "1",
        base: [0, 0, 0, 0, 0, 0, 0, 0],
        displays: &[du("%", 100.0)],
        default_display: None,
    },
    Unit {
        name: "rad",
        base: [0, 0, 0, 0, 0, 0, 0, 1],
        displays: &[du("deg", DEG)],
        default_display: Some("deg"),
    },
    Unit {
        name: "rad/s",
        base: [0, 0, -1, 0, 0, 0, 0, 1],
        displays: &[
            du("rpm", 60.0 / (2.0 * std::f64::consts::PI)),
            du("deg/s", DEG),
        ],
        default_display: Some("rpm"),
    },
    Unit {
        name: "rad/s2",
        base: [0, 0, -2, 0, 0, 0, 0, 1],
        displays: &[du("deg/s2", DEG)],
        default_display: None,
    },
    Unit {
        name: "Pa",
        base: [1, -1, -2, 0, 0, 0, 0, 0],
        displays: &[du("bar", 1e-5), du("MPa", 1e-6)],
        default_display: Some("bar"),
    },
    Unit {
        name: "m",
        base: [0, 1, 0, 0, 0, 0, 0, 0],
        displays: &[du("mm", 1e3)],
        default_display: Some("mm"),
    },
    Unit {
        name: "m/s",
        base: [0, 1, -1, 0, 0, 0, 0, 0],
        displays: &[du("mm/s", 1e3)],
        default_display: Some("mm/s"),
    },
    Unit {
        name: "m2",
        base: [0, 2, 0, 0, 0, 0, 0, 0],
        displays: &[du("mm2", 1e6)],
        default_display: Some("mm2"),
    },
    Unit {
        name: "m3",
        base: [0, 3, 0, 0, 0, 0, 0, 0],
        displays: &[du("cm3", 1e6), du("L", 1e3)],
        default_display: Some("cm3"),
    },
    Unit {
        name: "m3/s",
        base: [0, 3, -1, 0, 0, 0, 0, 0],
        displays: &[du("L/min", 6e4)],
        default_display: Some("L/min"),
    },
    Unit {
        name: "m3/(s.Pa)",
        base: [-1, 4, 1, 0, 0, 0, 0, 0],
        displays: &[du("(L/min)/bar", 6e4 * 1e5)],
        default_display: Some("(L/min)/bar"),
    },
    Unit {
        name: "m3/(s.Pa.rad)",
        base: [-1, 4, 1, 0, 0, 0, 0, -1],
        displays: &[],
        default_display: None,
    },
    Unit {
        name: "kg",
        base: [1, 0, 0, 0, 0, 0, 0, 0],
        displays: &[du("g", 1e3)],
        default_display: None,
    },
    Unit {
        name: "kg/m3",
        base: [1, -3, 0, 0, 0, 0, 0, 0],
        displays: &[],
        default_display: None,
    },
    Unit {
        name: "kg.m2",
        base: [1, 2, 0, 0, 0, 0, 0, 0],
        displays: &[],
        default_display: None,
    },
    Unit {
        name: "N",
        base: [1, 1, -2, 0, 0, 0, 0, 0],
        displays: &[du("kN", 1e-3)],
        default_display: None,
    },
    Unit {
        name: "N/m",
        base: [1, 0, -2, 0, 0, 0, 0, 0],
        displays: &[du("N/mm", 1e-3)],
        default_display: Some("N/mm"),
    },
    Unit {
        name: "N.s/m",
        base: [1, 0, -1, 0, 0, 0, 0, 0],
        displays: &[du("N.s/mm", 1e-3)],
        default_display: None,
    },
    Unit {
        name: "N.m",
        base: [1, 2, -2, 0, 0, 0, 0, 0],
        displays: &[],
        default_display: None,
    },
    Unit {
        name: "N.m.s/rad",
        base: [1, 2, -1, 0, 0, 0, 0, -1],
        displays: &[],
        default_display: None,
    },
    Unit {
        name: "N.m/Pa",
        base: [0, 3, 0, 0, 0, 0, 0, 0],
        displays: &[],
        default_display: None,
    },
    Unit {
        name: "W",
        base: [1, 2, -3, 0, 0, 0, 0, 0],
        displays: &[du("kW", 1e-3)],
        default_display: Some("kW"),
    },
    Unit {
        name: "J",
        base: [1, 2, -2, 0, 0, 0, 0, 0],
        displays: &[du("kJ", 1e-3)],
        default_display: None,
    },
    Unit {
        name: "s",
        base: [0, 0, 1, 0, 0, 0, 0, 0],
        displays: &[du("ms", 1e3)],
        default_display: None,
    },
    Unit {
        name: "1/rad",
        base: [0, 0, 0, 0, 0, 0, 0, -1],
        displays: &[du("1/deg", 1.0 / DEG)],
        default_display: None,
    },
    Unit {
        name: "Hz",
        base: [0, 0, -1, 0, 0, 0, 0, 0],
        displays: &[],
        default_display: None,
    },
    Unit {
        name: "A",
        base: [0, 0, 0, 1, 0, 0, 0, 0],
        displays: &[du("mA", 1e3)],
        default_display: Some("mA"),
    },
    Unit {
        name: "Pa.s",
        base: [1, -1, -1, 0, 0, 0, 0, 0],
        displays: &[du("mPa.s", 1e3)],
        default_display: None,
    },
];

/// Look up an SI unit by name.
pub fn lookup(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}

/// Convert `value` given in unit `given` (an SI unit name or one of its
/// display units) into the SI unit `si`. Errors name both units.
pub fn to_si(value: f64, given: &str, si: &str) -> Result<f64, String> {
    let unit = lookup(si).ok_or_else(|| format!("unknown SI unit '{si}'"))?;
    if given == unit.name {
        return Ok(value);
    }
    if let Some(d) = unit.displays.iter().find(|d| d.name == given) {
        return Ok((value - d.offset) / d.factor);
    }
    let allowed: Vec<&str> = std::iter::once(unit.name)
        .chain(unit.displays.iter().map(|d| d.name))
        .collect();
    Err(format!(
        "unit '{given}' is not allowed here{}; allowed: {}",
        not_taken_hint(given),
        allowed.join(", ")
    ))
}

/// Pa per psi.
const PSI: f64 = 6894.757293168;

/// Why a unit people often write is not in the table, with the conversion
/// (" (...)"), or "". psi is refused here as in measured-data files (the
/// Python package's `units.py`): those need the pressure reference, gauge or
/// absolute, written into the unit (`bar(g)`), and psi would need the same
/// (psig/psia) for a factor nobody in this library's data uses.
pub fn not_taken_hint(given: &str) -> String {
    if given.trim().to_lowercase().starts_with("psi") {
        format!(
            " (psi is not taken, as in measured-data files: convert, 1 psi = {:.7} bar)",
            PSI / 1e5
        )
    } else {
        String::new()
    }
}

/// Convert an SI value to a display unit of `si`.
pub fn from_si(value: f64, si: &str, display: &str) -> Option<f64> {
    let unit = lookup(si)?;
    if display == si {
        return Some(value);
    }
    unit.displays
        .iter()
        .find(|d| d.name == display)
        .map(|d| d.factor * value + d.offset)
}

/// Shorthand used by the model builders.
pub fn u(name: &str) -> &'static Unit {
    match lookup(name) {
        Some(u) => u,
        None => &UNITS[0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_round_trip() {
        assert!((to_si(200.0, "bar", "Pa").unwrap() - 2e7).abs() < 1e-6);
        assert!((to_si(1500.0, "rpm", "rad/s").unwrap() - 157.079_632_679_489_66).abs() < 1e-9);
        assert!((to_si(60.0, "L/min", "m3/s").unwrap() - 1e-3).abs() < 1e-15);
        assert!((from_si(0.349_065_850_398_865_9, "rad", "deg").unwrap() - 20.0).abs() < 1e-12);
        let e = to_si(1.0, "psi", "Pa").unwrap_err();
        assert!(e.contains("psi") && e.contains("bar"), "{e}");
        // the conversion, as the measured-data reader gives it
        assert!(e.contains("1 psi = 0.0689476 bar"), "{e}");
    }

    #[test]
    fn default_displays_exist() {
        for u in UNITS {
            if let Some(d) = u.default_display {
                assert!(u.displays.iter().any(|x| x.name == d), "{}", u.name);
            }
        }
    }
}
