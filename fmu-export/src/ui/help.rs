//! The help texts of the parameter library's commands (`fmu-export <COMMAND> --help`).

pub const LIST_HELP: &str = "\
fmu-export list: the machines in the parameter library

USAGE:
    fmu-export list [--machines <DIR>]

Prints one row per description file in the library folder, sorted by series and
size: series, size, model identifier (what the other commands take), the
catalogue displacement when the file gives one, and the file. A file that does
not build is listed with the first problem found in it.

OPTIONS:
    --machines <DIR>   The library folder (default: <workspace>/machines).
    -h, --help         Print this help.
";

pub const SHOW_HELP: &str = "\
fmu-export show: a machine's parameter sheet

USAGE:
    fmu-export show <MACHINE> [--group <G>] [--units file|display|si] [--machines <DIR>]

Prints the module choices (with the alternatives each slot allows), then every
parameter grouped into the sections of the thesis's parameter sheet, in model
order: name, value, unit, allowed range, provenance (thesis, catalogue,
derived, assumed) with its note, and description. A parameter the file does
not give is marked 'default' (the model's own value). The sheet ends with a
count of the values by provenance, so you see how much is assumed.

ARGUMENTS:
    <MACHINE>          A model identifier from `fmu-export list` (e.g. PVplus_360),
                       or the path of a description file (*.json).

OPTIONS:
    --group <G>        Only the sections whose name contains G (case-insensitive),
                       e.g. --group spring.
    --units <U>        Unit of the values and ranges:
                         file     the unit the description file writes (default;
                                  the display unit for values the file omits),
                         display  the display unit the FMU proposes (bar, deg, mm, ...),
                         si       SI units (Pa, rad, m, ...), as inside the FMU.
    --machines <DIR>   The library folder (default: <workspace>/machines).
    -h, --help         Print this help.
";

pub const BUILD_ONE_HELP: &str = "\
fmu-export build-one: build an FMU of a library machine with changed parameters

USAGE:
    fmu-export build-one <MACHINE> --out <DIR> [--set <NAME>=<VALUE>[UNIT]]...
                         [--id <IDENTIFIER>] [--lib <LIB.so>] [--binary <PLATFORM>=<FILE>]... [--machines <DIR>]

Copies the machine's description with your changes into a temporary folder (the
thesis's 'current model' sheet) and packs it into <DIR>/<IDENTIFIER>.fmu. The
library file is never modified. Each changed value gets provenance 'assumed' with
the note 'set on the command line'; the FMU's documentation shows it. Changing
pumping_group.z, d_piston or Rb regenerates the shipped (generated) pulsation
table from the new values at initialization; a table that was not generated is
refused for other values, naming them.

ARGUMENTS:
    <MACHINE>          A model identifier from `fmu-export list` (e.g. PVplus_360),
                       or the path of a description file (*.json).

OPTIONS:
    --out <DIR>        Folder the FMU is written to; created if missing.
    --set <N>=<V>[U]   Change parameter N to value V in unit U; repeat for more.
                       Examples: --set swivel.beta_max=18deg
                                 --set machine.pressure_rated=320bar
                                 --set friction.coulomb=12
                       Without a unit the value is in the unit the description file
                       writes for that parameter (SI if the file omits it). The unit
                       must be the parameter's SI unit or one of its display units;
                       the value must lie in the parameter's range. `fmu-export show`
                       lists the names, units and ranges. The values are applied
                       before the file is checked, so a file that does not build as it
                       is (a `transform` output whose geometry does not close) can be
                       repaired here. Module choices (module.<slot>) are switched with
                       `fmu-export transform`, not --set.
    --id <IDENTIFIER>  Model identifier of the new FMU (letters, digits, '_'); default
                       <MACHINE's identifier>_custom, so the library's own FMU name is
                       used only when you ask for it here.
    --lib <LIB.so>     The shared library built from fmu-core (default:
                       <workspace>/target/release/libaxial_piston_fmu.so; build it with
                       cargo build --release -p fmu-core).
    --binary <PLATFORM>=<FILE>
                       A prebuilt library of another platform to pack as well:
                       win64=<x.dll> or darwin64=<x.dylib> (see the README, \"Other
                       platforms\"); repeat per platform.
    --machines <DIR>   The library folder (default: <workspace>/machines).
    -h, --help         Print this help.
";

pub const TRANSFORM_HELP: &str = "\
fmu-export transform: a new machine from a library machine with other modules

USAGE:
    fmu-export transform <MACHINE> --modules <SLOT>=<CHOICE>[,<SLOT>=<CHOICE>]... --out <FILE>
                         [--id <IDENTIFIER>] [--title <T>] [--series <S>] [--size <S>]
                         [--force] [--machines <DIR>]

Writes a description file for a new machine: <MACHINE>'s description with the
module choices switched. Parameters the new modules no longer use are dropped;
those they keep are kept. Parameters the new modules need are copied from another
library machine that has them (provenance 'assumed', note 'copied from <machine>
as a starting point'); any that no library machine has are written with value
null and listed: fill them in, the file does not build until then.
`fmu-export show <MACHINE>` lists the slots and the choices each allows.

ARGUMENTS:
    <MACHINE>          A model identifier from `fmu-export list` (e.g. PVplus_360),
                       or the path of a description file (*.json).

OPTIONS:
    --modules <LIST>   Module choices to switch, e.g. --modules servo_spring=none or
                       --modules servo_spring=none,pulsation=off; may be repeated.
    --out <FILE>       The description file to write. An existing file is not
                       replaced unless --force is given; <MACHINE>'s own file never.
    --id <IDENTIFIER>  Model identifier of the new machine; default: the file name
                       of <FILE> without .json if it is a valid identifier, else
                       <MACHINE's identifier>_transformed.
    --title <T>        Title of the new machine (default: derived from <MACHINE>'s).
    --series <S>       Series of the new machine (default: none).
    --size <S>         Size of the new machine (default: none).
    --force            Replace <FILE> if it exists.
    --machines <DIR>   The library folder, also searched for parameter values
                       (default: <workspace>/machines).
    -h, --help         Print this help.

Extra resources (the pulsation table) stay listed as in <MACHINE>; they are
looked up in the folder resources/ beside <FILE>. A pulsation table records the
pumping-group parameters it was made for (z, d_piston, Rb): when the new
machine's differ, a generated table (the shipped ones) is regenerated from the
new machine's own parameters at initialization, and any other table is refused
with the parameters that differ.
";

pub const PULSATION_TABLE_HELP: &str = "\
fmu-export pulsation-table: derive a machine's pulsation tables from its piston model

USAGE:
    fmu-export pulsation-table <MACHINE>... [--check] [--machines <DIR>]
    fmu-export pulsation-table --all [--check] [--machines <DIR>]
    fmu-export pulsation-table <MACHINE> --cycle <FILE.csv> [--motor]

Runs the machine's piston model (one displacement chamber with the valve plate's
openings, the orifice law, the gap leakage and the fluid model, summed over the
pistons) to its steady cycle at the reference point - largest swivel angle,
rated pressure above 1 bar absolute, rated speed - and writes the pump table
(port B at the high pressure) and, where the description lists one, the motor
table (port A at the high pressure) into the files the description names in its
resources folder, with provenance 'derived' and a header that names this
command and every input. The valve-plate geometry is assumed (no manufacturer
data): see the valve_plate.* parameters in `fmu-export show <MACHINE>`.

A machine FMU whose parameters differ from those a shipped table records
derives its table anew at initialization, so changing a valve-plate, fluid or
pumping-group parameter needs no new table file.

ARGUMENTS:
    <MACHINE>          A model identifier (e.g. PVplus_360) or a description file.

OPTIONS:
    --all              Every machine of the library that lists a pulsation table.
    --check            Write nothing; report each table as up to date or DIFFERS
                       (exit status 1 when any differs).
    --cycle <FILE.csv> Write no table: one revolution of the machine's steady pump
                       cycle at its rated point instead (piston pressure, opening
                       areas, port flows, shaft torque and swivel moment from the
                       pistons, the table's moment; units in the header).
    --motor            With --cycle: the motor cycle (port A pressurised).
    --machines <DIR>   The library folder (default: <workspace>/machines).
    -h, --help         Print this help.
";

pub const UNIT_FILES_HELP: &str = "\
fmu-export unit-files: write the library's unit description files (a machine with its controller)

USAGE:
    fmu-export unit-files [--check] [--machines <DIR>]

For every machine of a series with a usual controller (PVplus + MMC, V14 and V12
+ HP) writes <DIR>/units/<machine>_<controller>.json: a unit FMU's description
(parts, internal connections, the unit's inputs) with the controller sized for
that size. The controller is sized for one machine (the MMC for the PVplus 360,
the HP for the V14-110); for another size its metering widths and largest
metering area are scaled with the swept volume of the setting piston's control
face (pi/4 d_control^2 stroke), so the setting piston crosses its stroke in the
same time at the same pressures, and the HP's feedback.piston_stroke is the
size's own stroke. The spool, springs and pressure setting are kept, so the
static characteristic is the same for every size. Each sized value has
provenance 'derived' and a note with the ratio and this command.

OPTIONS:
    --check            Compare with the files on disk instead of writing; exit
                       non-zero if any differs.
    --machines <DIR>   The library folder (default: <workspace>/machines).
";

pub const DATASHEET_HELP: &str = "\
fmu-export datasheet: write a machine FMU's documentation page with its datasheet

USAGE:
    fmu-export datasheet <MACHINE> [--out <FILE.html>] [--cache <DIR>] [--machines <DIR>]

Simulates the machine's FMU model (the code the FMU's binary runs) and writes the
page the FMU carries as documentation/index.html, byte for byte: volumetric,
hydromechanical and overall efficiency over pressure at three speeds and over
swivel angle, torque and power at the rated point, stroke and destroke times of
the setting system (10-90 %), and the flow-ripple spectrum of the piston-resolved
model, each as an SVG chart with its numbers in a table. Takes a few seconds.

ARGUMENTS:
    <MACHINE>          A model identifier (e.g. PVplus_360) or a description file
                       of kind 'machine'.

OPTIONS:
    --out <FILE.html>  File to write (default: <modelIdentifier>_datasheet.html in the
                       current folder); its folder must exist.
    --cache <DIR>      Reuse and store finished datasheets in DIR, keyed by a hash of
                       the description file, its resources and this program's build
                       (`cargo xtask build-fmus` uses target/datasheet-cache).
    --machines <DIR>   The machine library folder (default: <workspace>/machines).
    -h, --help         Print this help.
";
